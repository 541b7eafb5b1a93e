#include "scene/nodes/generalface.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "draw/facet_buffers.h"
#include "scene/fields.h"
#include "scene/mesh_output.h"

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

}  // namespace

GeneralFaceNode::GeneralFaceNode(const slf::Statement& st, Diagnostics& d)
    : GeometryNode(NodeKind::GeneralFace, st, d) {
  if (!st.positional.empty()) outer_.ids = list_words(st.positional[0]);
  for (const std::vector<Slot>& contour : fields_.occurrences("contour")) {
    PointList pl;
    for (const Slot& s : contour) pl.ids.push_back(s.source.text);
    contours_.push_back(std::move(pl));
  }
}

void GeneralFaceNode::resolve(Scene& s, Diagnostics& d) {
  outer_.resolve(s, "generalface " + id(), loc(), d);
  for (PointList& c : contours_) c.resolve(s, "generalface " + id() + " contour", loc(), d);
}

void GeneralFaceNode::add_inputs(RefreshContext&, InputSignatures& in) {
  in.topology = mix(in.topology, outer_.identity_sig());
  in.geometry = mix(in.geometry, outer_.position_sig());
  for (const PointList& c : contours_) {
    in.topology = mix(in.topology, c.identity_sig());
    in.geometry = mix(in.geometry, c.position_sig());
  }
}

void GeneralFaceNode::read_input() {
  input_.outer = outer_.positions();
  input_.contours.clear();
  for (const PointList& c : contours_) input_.contours.push_back(c.positions());
  // -1 (the default): the seed's y-monotone sweep; a terrain Delaunay type picks the
  // starting triangulation.
  input_.type = static_cast<int>(fields_.flag<algo::DelaunayType>("type"));
  input_.accuracy = fields_.flag<geom::Accuracy>("accuracy");
  input_.randomize = fields_.scalar("random").as_bool();
  lo_ = glm::dvec3(1e300);
  hi_ = glm::dvec3(-1e300);
  for (const glm::dvec3& p : input_.outer) {
    lo_ = glm::min(lo_, p);
    hi_ = glm::max(hi_, p);
  }
  tol_ = std::max(1e-9, 1e-3 * glm::length(hi_ - lo_));
}

// Moved points re-triangulate (the default evaluate_geometry): a constrained
// triangulation has no flip repair here.
void GeneralFaceNode::evaluate_topology(RefreshContext& ctx) {
  read_input();
  algo::GeneralFaceResult r = algo::triangulate_general_face(input_, mesh_);
  report_messages(ctx.diags(), *this, r.warnings, r.errors);
  set_extra(stats_, "monotone_pieces", static_cast<double>(r.stats.monotone_pieces));
  set_extra(stats_, "area", r.stats.area);
}

void GeneralFaceNode::evaluate_view(RefreshContext& ctx) {
  out_.draw_surface = fields_.scalar("drawCDT").as_bool();
  std::vector<std::vector<glm::dvec3>> loops = {input_.outer};
  loops.insert(loops.end(), input_.contours.begin(), input_.contours.end());
  if (fields_.scalar("drawcontours").as_bool())
    set_overlay(out_.overlays, loops_overlay(OverlayKind::Contours, glm::vec4(1, 1, 1, 1), 2.5f, loops));
  else
    clear_overlay(out_.overlays, OverlayKind::Contours);
  if (fields_.scalar("drawvertices").as_bool()) {
    std::vector<glm::dvec3> sites;
    for (const auto& l : loops) sites.insert(sites.end(), l.begin(), l.end());
    set_overlay(out_.overlays, sites_overlay(sites));
  } else {
    clear_overlay(out_.overlays, OverlayKind::Sites);
  }
  const bool want_voronoi = fields_.flag<slf::VoronoiType>("voronoi") != slf::VoronoiType::Off;
  const bool want_offsets = fields_.scalar("drawoffset").as_bool() && fields_.scalar("offsets").as_int() > 0;
  clear_overlay(out_.overlays, OverlayKind::Voronoi);
  clear_overlay(out_.overlays, OverlayKind::Offsets);
  out_.surfaces.clear();
  if (!(want_voronoi || want_offsets) || mesh_.facet_count() == 0) return;
  const algo::SegmentVoronoi& vd = cache_.diagram(input_, tol_);
  report_messages(ctx.diags(), *this, vd.warnings, {});
  for (const std::string& e : vd.errors)
    if (ctx.diags().once(id() + ":vde:" + e)) ctx.diags().error(loc(), "generalface " + id() + ": Voronoi: " + e);
  if (want_voronoi) draw_voronoi(ctx, vd, lo_, hi_);
  if (want_offsets) draw_offsets(ctx, vd);
  set_extra(stats_, "voronoi_builds", static_cast<double>(cache_.diagram_builds()));
  set_extra(stats_, "offset_traces", static_cast<double>(cache_.trace_stats().traces));
}

void GeneralFaceNode::draw_offsets(RefreshContext& ctx, const algo::SegmentVoronoi& vd) {
  const Slot& offsets = fields_.scalar("offsets");
  int n = offsets.as_int();
  if (n > algo::kMaxOffsetSets) {
    if (ctx.diags().once(id() + ":offsets:" + std::to_string(n)))
      ctx.diags().warning(offsets.source.loc, "generalface " + id() + ": offsets " + std::to_string(n) +
                                                  " is more than the " + std::to_string(algo::kMaxOffsetSets) +
                                                  " slideview draws; using " + std::to_string(algo::kMaxOffsetSets));
    n = algo::kMaxOffsetSets;
  }
  std::vector<std::string> warns;
  auto sets = cache_.offsets(n, fields_.scalar("offsetmin").number, fields_.scalar("offsetmax").number, tol_, &warns);
  report_messages(ctx.diags(), *this, warns, {});
  std::vector<std::vector<glm::dvec3>> off3;
  for (const auto& set : sets)
    for (const algo::OffsetContour& c : set) {
      auto& l = off3.emplace_back();
      for (const glm::dvec2& p : c.points) l.push_back(vd.to3d(p));
    }
  set_overlay(out_.overlays, loops_overlay(OverlayKind::Offsets, glm::vec4(0.3f, 1.0f, 0.4f, 1.0f), 2.0f, off3));
}

void GeneralFaceNode::draw_voronoi(RefreshContext& ctx, const algo::SegmentVoronoi& vd, glm::dvec3 lo, glm::dvec3 hi) {
  const auto v = static_cast<int>(fields_.flag<slf::VoronoiType>("voronoi"));
  if (v == 4 || v == 5) {
    if (v == 5 && ctx.diags().once(id() + ":planes"))
      ctx.diags().warning(fields_.scalar("voronoi").source.loc, "generalface " + id() +
                                                   ": SLF_VORONOI_PLANES applies to point sites; drawing CONES");
    algo::ConeGeometry cg = algo::voronoi_cones(vd, glm::length(hi - lo));
    // The cones slope down from the face's plane; keep them a thin layer under it.
    ExtraSurface es;
    MeshBuffers& b = es.buffers;
    b.id = draw::new_buffer_id();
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

}  // namespace slv::scene
