// generalface (seed "generalface"): a planar face with holes, triangulated as a
// constrained Delaunay triangulation; optionally its generalized Voronoi diagram and
// Euclidean offset contours. The diagram is cached: changing only offsets/offsetmin/
// offsetmax re-traces the contours from it (stats: voronoi_builds vs offset_traces).
#include <algorithm>
#include <chrono>

#include <glm/geometric.hpp>

#include "nodes/generalface/generalface.h"
#include "scene/facet_buffers.h"
#include "scene/fields.h"
#include "scene/mesh_output.h"
#include "scene/object_node.h"
#include "scene/point_cloud_nodes.h"
#include "scene/point_list.h"

namespace slv::scene {

namespace {

Overlay loops_overlay(OverlayKind kind, glm::vec4 color, float width,
                      const std::vector<std::vector<glm::dvec3>>& loops) {
  Overlay o;
  o.kind = kind;
  o.lines.color = color;
  o.lines.width_px = width;
  for (const auto& loop : loops)
    for (size_t i = 0; i < loop.size(); ++i) {
      o.lines.points.push_back(glm::vec3(loop[i]));
      o.lines.points.push_back(glm::vec3(loop[(i + 1) % loop.size()]));
    }
  return o;
}

class GeneralFaceNode : public GeometryNode {
 public:
  GeneralFaceNode(const slf::Statement& st, Diagnostics& d)
      : GeometryNode(NodeKind::GeneralFace, st.keyword, st.id, st.loc) {
    read_common_fields(st, common);
    if (!st.positional.empty()) outer_.ids = list_words(st.positional[0]);
    for (const slf::Field* f : st.fields_named("contour")) {
      PointList pl;
      for (const slf::Arg& a : f->args) {
        std::vector<std::string> w = list_words(a);
        pl.ids.insert(pl.ids.end(), w.begin(), w.end());
      }
      contours_.push_back(std::move(pl));
    }
    // No `type` field: the seed's y-monotone algorithm; a given type picks a terrain
    // Delaunay algorithm as the starting triangulation.
    has_type_ = st.field("type") != nullptr;
    type_ = read_scalar(st, "type", 3.0);
    voronoi_ = read_scalar(st, "voronoi", 0.0);
    accuracy_ = read_scalar(st, "accuracy", 1.0);
    random_ = read_scalar(st, "random", 0.0);
    offsets_ = read_scalar(st, "offsets", 0.0);
    offsetmin_ = read_scalar(st, "offsetmin", 0.0);
    offsetmax_ = read_scalar(st, "offsetmax", 0.0);
    drawcontours_ = read_scalar(st, "drawcontours", 0.0);
    drawvertices_ = read_scalar(st, "drawvertices", 0.0);
    drawcdt_ = read_scalar(st, "drawCDT", 1.0);
    drawoffset_ = read_scalar(st, "drawoffset", 0.0);
    warn_unimplemented(st, kExtraTerrainFields, d);
  }
  void collect_slots(SlotTable& t) override {
    GeometryNode::collect_slots(t);
    for (Slot* s : {&type_, &voronoi_, &accuracy_, &random_, &offsets_, &offsetmin_, &offsetmax_, &drawcontours_,
                    &drawvertices_, &drawcdt_, &drawoffset_})
      t.add(s);
  }
  void resolve(Scene& s, Diagnostics& d) override {
    outer_.resolve(s, "generalface " + id(), loc(), d);
    for (PointList& c : contours_) c.resolve(s, "generalface " + id() + " contour", loc(), d);
    geo_sig_ = 0;
  }
  const qe::Mesh* mesh() const override { return &mesh_; }

  void refresh(RefreshContext& ctx) override {
    uint64_t gsig = mix(mix(mix(outer_.identity_sig(), outer_.position_sig()), type_.version),
                        mix(accuracy_.version, random_.version));
    for (const PointList& c : contours_) gsig = mix(mix(gsig, c.identity_sig()), c.position_sig());
    uint64_t osig = mix(mix(offsets_.version, offsetmin_.version), mix(offsetmax_.version, drawoffset_.version));
    uint64_t vsig = mix(mix(voronoi_.version, drawcontours_.version), mix(drawvertices_.version, drawcdt_.version));
    if (gsig == geo_sig_ && osig == off_sig_ && vsig == view_sig_) return;
    auto t0 = std::chrono::steady_clock::now();
    input_.outer = outer_.positions();
    input_.contours.clear();
    for (const PointList& c : contours_) input_.contours.push_back(c.positions());
    input_.type = has_type_ ? std::clamp(type_.as_int(), 0, 5) : nodes::kGeneralFaceYMonotone;
    input_.accuracy = static_cast<geom::Accuracy>(std::clamp(accuracy_.as_int(), 0, 2));
    input_.randomize = random_.as_bool();
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::dvec3& p : input_.outer) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    tol_ = std::max(1e-9, 1e-3 * glm::length(hi - lo));
    if (gsig != geo_sig_) {
      nodes::GeneralFaceResult r = nodes::triangulate_general_face(input_, mesh_);
      for (const std::string& w : r.warnings)
        if (ctx.diags().once(id() + ":" + w)) ctx.diags().warning(loc(), "generalface " + id() + ": " + w);
      for (const std::string& e : r.errors)
        if (ctx.diags().once(id() + ":" + e)) ctx.diags().error(loc(), "generalface " + id() + ": " + e);
      publisher_.publish(mesh_, out_, stats_, true);
      if (geo_sig_ == 0) ++stats_.topology_builds;
      else ++stats_.geometry_updates;
      set_extra(stats_, "monotone_pieces", static_cast<double>(r.stats.monotone_pieces));
      set_extra(stats_, "area", r.stats.area);
    }
    out_.draw_surface = drawcdt_.as_bool();
    // Overlays.
    std::vector<std::vector<glm::dvec3>> loops = {input_.outer};
    loops.insert(loops.end(), input_.contours.begin(), input_.contours.end());
    if (drawcontours_.as_bool())
      set_overlay(out_.overlays, loops_overlay(OverlayKind::Contours, glm::vec4(1, 1, 1, 1), 2.5f, loops));
    else
      clear_overlay(out_.overlays, OverlayKind::Contours);
    if (drawvertices_.as_bool()) {
      Overlay o;
      o.kind = OverlayKind::Sites;
      o.points.color = glm::vec4(1.0f, 0.35f, 0.1f, 1.0f);
      o.points.size_px = 7.0f;
      for (const auto& l : loops)
        for (const glm::dvec3& p : l) o.points.points.push_back(glm::vec3(p));
      set_overlay(out_.overlays, std::move(o));
    } else {
      clear_overlay(out_.overlays, OverlayKind::Sites);
    }
    bool want_voronoi = voronoi_.as_int() > 0;
    bool want_offsets = drawoffset_.as_bool() && offsets_.as_int() > 0;
    clear_overlay(out_.overlays, OverlayKind::Voronoi);
    clear_overlay(out_.overlays, OverlayKind::Offsets);
    out_.surfaces.clear();
    if ((want_voronoi || want_offsets) && mesh_.facet_count() > 0) {
      const nodes::SegmentVoronoi& vd = cache_.diagram(input_, tol_);
      for (const std::string& w : vd.warnings)
        if (ctx.diags().once(id() + ":vd:" + w)) ctx.diags().warning(loc(), "generalface " + id() + ": " + w);
      for (const std::string& e : vd.errors)
        if (ctx.diags().once(id() + ":vde:" + e)) ctx.diags().error(loc(), "generalface " + id() + ": Voronoi: " + e);
      if (want_voronoi) draw_voronoi(ctx, vd, lo, hi);
      if (want_offsets) {
        std::vector<std::string> warns;
        int n = offsets_.as_int();
        if (n > nodes::kMaxOffsetSets) {
          if (ctx.diags().once(id() + ":offsets:" + std::to_string(n)))
            ctx.diags().warning(offsets_.source.loc, "generalface " + id() + ": offsets " + std::to_string(n) +
                                                         " is more than the " + std::to_string(nodes::kMaxOffsetSets) +
                                                         " slideview draws; using " +
                                                         std::to_string(nodes::kMaxOffsetSets));
          n = nodes::kMaxOffsetSets;
        }
        auto sets = cache_.offsets(n, offsetmin_.number, offsetmax_.number, tol_, &warns);
        for (const std::string& w : warns)
          if (ctx.diags().once(id() + ":off:" + w)) ctx.diags().warning(loc(), "generalface " + id() + ": " + w);
        std::vector<std::vector<glm::dvec3>> off3;
        for (const auto& set : sets)
          for (const nodes::OffsetContour& c : set) {
            auto& l = off3.emplace_back();
            for (const glm::dvec2& p : c.points) l.push_back(vd.to3d(p));
          }
        set_overlay(out_.overlays, loops_overlay(OverlayKind::Offsets, glm::vec4(0.3f, 1.0f, 0.4f, 1.0f), 2.0f, off3));
      }
      set_extra(stats_, "voronoi_builds", static_cast<double>(cache_.diagram_builds()));
      set_extra(stats_, "offset_traces", static_cast<double>(cache_.trace_stats().traces));
    }
    geo_sig_ = gsig;
    off_sig_ = osig;
    view_sig_ = vsig;
    stats_.eval_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  void draw_voronoi(RefreshContext& ctx, const nodes::SegmentVoronoi& vd, glm::dvec3 lo, glm::dvec3 hi) {
    int v = voronoi_.as_int();
    if (v == 4 || v == 5) {
      if (v == 5 && ctx.diags().once(id() + ":planes"))
        ctx.diags().warning(voronoi_.source.loc, "generalface " + id() +
                                                     ": SLF_VORONOI_PLANES applies to point sites; drawing CONES");
      nodes::ConeGeometry cg = nodes::voronoi_cones(vd, glm::length(hi - lo));
      // The cones slope down from the face's plane; keep them a thin layer under it.
      ExtraSurface es;
      MeshBuffers& b = es.buffers;
      b.id = new_buffer_id();
      b.topology_version = b.geometry_version = 1;
      glm::dvec3 n = glm::normalize(glm::cross(vd.axis_u, vd.axis_v));
      double extent = glm::length(hi - lo);
      glm::dvec3 blo(1e300), bhi(-1e300);
      for (size_t i = 0; i < cg.positions.size(); ++i) {
        glm::dvec3 p(cg.positions[i]);
        double h = glm::dot(p - vd.origin, n);           // <= 0: below the face
        glm::dvec3 flat = p - h * n;                      // onto the face plane
        glm::dvec3 q = flat + n * (-0.01 * extent + 0.01 * h / std::max(extent, 1e-12));
        b.positions.push_back(glm::vec3(q));
        b.normals.push_back(glm::vec3(n));
        b.colors.emplace_back(cg.colors[i], 1.0f);
        blo = glm::min(blo, q);
        bhi = glm::max(bhi, q);
      }
      b.triangles = cg.triangles;
      b.bbox_min = glm::vec3(blo);
      b.bbox_max = glm::vec3(bhi);
      out_.surfaces.push_back(std::move(es));
      return;
    }
    Overlay o;
    o.kind = OverlayKind::Voronoi;
    o.lines.color = glm::vec4(0.2f, 0.85f, 1.0f, 1.0f);
    o.lines.width_px = 2.0f;
    for (size_t e = 0; e < vd.edge_polyline.size(); ++e) {
      // The normals at segment endpoints separate a segment from its own endpoint:
      // part of the diagram's structure, not a bisector worth drawing.
      if (e < vd.edge_secondary.size() && vd.edge_secondary[e]) continue;
      const auto& pl = vd.edge_polyline[e];
      for (size_t i = 0; i + 1 < pl.size(); ++i) {
        o.lines.points.push_back(glm::vec3(vd.to3d(pl[i])));
        o.lines.points.push_back(glm::vec3(vd.to3d(pl[i + 1])));
      }
    }
    set_overlay(out_.overlays, std::move(o));
  }

  PointList outer_;
  std::vector<PointList> contours_;
  bool has_type_ = false;
  Slot type_, voronoi_, accuracy_, random_, offsets_, offsetmin_, offsetmax_, drawcontours_, drawvertices_, drawcdt_,
      drawoffset_;
  nodes::GeneralFaceInput input_;
  nodes::OffsetCache cache_;
  double tol_ = 1e-3;
  qe::Mesh mesh_;
  MeshPublisher publisher_;
  uint64_t geo_sig_ = 0, off_sig_ = 0, view_sig_ = 0;
};

}  // namespace

std::unique_ptr<Node> make_generalface_node(const slf::Statement& st, Diagnostics& d) {
  return std::make_unique<GeneralFaceNode>(st, d);
}

}  // namespace slv::scene
