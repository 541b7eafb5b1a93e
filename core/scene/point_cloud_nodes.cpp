// convexhull and terrain: nodes over a list of points (seed "convexhull", "terrain").
// Both recompute when the points move; the terrain repairs its triangulation by edge
// flips from the previous one when no triangle inverted (stats show which happened).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "nodes/delaunay/delaunay.h"
#include "nodes/delaunay/site_surfaces.h"
#include "nodes/delaunay/voronoi.h"
#include "nodes/hull/hull.h"
#include "scene/facet_buffers.h"
#include "scene/fields.h"
#include "scene/mesh_output.h"
#include "scene/object_node.h"
#include "scene/point_cloud_nodes.h"
#include "scene/point_list.h"

namespace slv::scene {

namespace {

geom::Accuracy accuracy_of(const Slot& s) {
  int a = std::clamp(s.as_int(), 0, 2);
  return static_cast<geom::Accuracy>(a);
}

void report_once(Diagnostics& d, SourceLoc loc, const std::string& who, const std::vector<std::string>& msgs,
                 bool error) {
  for (const std::string& m : msgs) {
    if (!d.once(who + ":" + m)) continue;
    if (error) d.error(loc, who + ": " + m);
    else d.warning(loc, who + ": " + m);
  }
}

Overlay sites_overlay(const std::vector<glm::dvec3>& pts) {
  Overlay o;
  o.kind = OverlayKind::Sites;
  o.points.color = glm::vec4(1.0f, 0.35f, 0.1f, 1.0f);
  o.points.size_px = 7.0f;
  for (const glm::dvec3& p : pts) o.points.points.push_back(glm::vec3(p));
  return o;
}

// ---- convexhull ---------------------------------------------------------------------
class ConvexHullNode : public GeometryNode {
 public:
  ConvexHullNode(const slf::Statement& st, Diagnostics& d)
      : GeometryNode(NodeKind::ConvexHull, st.keyword, st.id, st.loc) {
    read_common_fields(st, common);
    if (!st.positional.empty()) points_.ids = list_words(st.positional[0]);
    accuracy_ = read_scalar(st, "accuracy", 1.0);
    (void)d;
  }
  void collect_slots(SlotTable& t) override {
    GeometryNode::collect_slots(t);
    t.add(&accuracy_);
  }
  void resolve(Scene& s, Diagnostics& d) override {
    points_.resolve(s, "convexhull " + id(), loc(), d);
    sig_ = 0;
  }
  const qe::Mesh* mesh() const override { return &mesh_; }
  void refresh(RefreshContext& ctx) override {
    uint64_t sig = mix(mix(points_.identity_sig(), points_.position_sig()), accuracy_.version);
    if (sig == sig_) return;
    bool first = sig_ == 0 || points_.identity_sig() != ids_;
    sig_ = sig;
    ids_ = points_.identity_sig();
    auto t0 = std::chrono::steady_clock::now();
    std::vector<glm::dvec3> pts = points_.positions();
    // Moving points change the hull's topology in general: recompute it.
    nodes::HullResult r = nodes::convex_hull(pts, accuracy_of(accuracy_), mesh_);
    report_once(ctx.diags(), loc(), "convexhull " + id(), r.warnings, false);
    report_once(ctx.diags(), loc(), "convexhull " + id(), r.errors, true);
    publisher_.publish(mesh_, out_, stats_, true);
    if (first) ++stats_.topology_builds;
    else ++stats_.geometry_updates;
    set_extra(stats_, "hull_recomputes", static_cast<double>(++recomputes_));
    stats_.eval_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  PointList points_;
  Slot accuracy_;
  qe::Mesh mesh_;
  MeshPublisher publisher_;
  uint64_t sig_ = 0, ids_ = 0, recomputes_ = 0;
};

// ---- terrain --------------------------------------------------------------------------
class TerrainNode : public GeometryNode {
 public:
  TerrainNode(const slf::Statement& st, Diagnostics& d) : GeometryNode(NodeKind::Terrain, st.keyword, st.id, st.loc) {
    read_common_fields(st, common);
    if (!st.positional.empty()) points_.ids = list_words(st.positional[0]);
    type_ = read_scalar(st, "type", 3.0);       // DIVIDE_AND_CONQUER (spec 11.1)
    voronoi_ = read_scalar(st, "voronoi", 0.0); // SLF_VORONOI_OFF
    accuracy_ = read_scalar(st, "accuracy", 1.0);
    random_ = read_scalar(st, "random", 0.0);
    drawdelaunay_ = read_scalar(st, "drawdelaunay", 1.0);
    drawvertices_ = read_scalar(st, "drawvertices", 0.0);
    warn_unimplemented(st, kExtraTerrainFields, d);
  }
  void collect_slots(SlotTable& t) override {
    GeometryNode::collect_slots(t);
    for (Slot* s : {&type_, &voronoi_, &accuracy_, &random_, &drawdelaunay_, &drawvertices_}) t.add(s);
  }
  void resolve(Scene& s, Diagnostics& d) override {
    points_.resolve(s, "terrain " + id(), loc(), d);
    topo_sig_ = 0;
  }
  const qe::Mesh* mesh() const override { return &mesh_; }

  void refresh(RefreshContext& ctx) override {
    uint64_t tsig = mix(mix(mix(points_.identity_sig(), type_.version), accuracy_.version), random_.version);
    uint64_t gsig = points_.position_sig();
    uint64_t vsig = mix(mix(voronoi_.version, drawvertices_.version), drawdelaunay_.version);
    if (tsig == topo_sig_ && gsig == geom_sig_ && vsig == view_sig_) return;
    auto t0 = std::chrono::steady_clock::now();
    std::vector<glm::dvec3> pts = points_.positions();
    std::vector<glm::dvec2> xy;
    xy.reserve(pts.size());
    for (const glm::dvec3& p : pts) xy.emplace_back(p.x, p.y);
    bool topology = false;
    if (tsig != topo_sig_) {
      triangulate(ctx, xy);
      topology = true;
      ++stats_.topology_builds;
    } else if (gsig != geom_sig_) {
      bool xy_moved = xy.size() != last_xy_.size() || !std::equal(xy.begin(), xy.end(), last_xy_.begin());
      if (xy_moved) {
        nodes::RepairStats rs;
        if (nodes::repair_by_flips(mesh_, xy, accuracy_of(accuracy_), &rs)) {
          set_extra(stats_, "delaunay_flip_repairs", static_cast<double>(++repairs_));
          set_extra(stats_, "delaunay_repair_flips", static_cast<double>(rs.flips));
          topology = rs.topology_changed();
        } else {
          triangulate(ctx, xy);
          set_extra(stats_, "delaunay_rebuilds", static_cast<double>(++rebuilds_));
          topology = true;
        }
      }
      ++stats_.geometry_updates;
    }
    // The triangulation is in XY; the heights come back from the points.
    for (size_t i = 0; i < pts.size() && i < mesh_.vertex_count(); ++i) mesh_.position[i] = pts[i];
    last_xy_ = xy;
    if (tsig != topo_sig_ || gsig != geom_sig_) publisher_.publish(mesh_, out_, stats_, topology);
    out_.draw_surface = drawdelaunay_.as_bool();
    build_voronoi(ctx, xy, pts);
    if (drawvertices_.as_bool()) {
      // Without the terrain surface the sites belong with the diagram in the plane.
      std::vector<glm::dvec3> where = pts;
      if (!out_.draw_surface && voronoi_.as_int() > 0)
        for (glm::dvec3& p : where) p.z = voronoi_plane_z_;
      set_overlay(out_.overlays, sites_overlay(where));
    } else {
      clear_overlay(out_.overlays, OverlayKind::Sites);
    }
    topo_sig_ = tsig;
    geom_sig_ = gsig;
    view_sig_ = vsig;
    stats_.eval_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  void triangulate(RefreshContext& ctx, const std::vector<glm::dvec2>& xy) {
    int t = type_.as_int();
    if (t < 0 || t > 5) {
      if (ctx.diags().once(id() + ":dtype:" + std::to_string(t)))
        ctx.diags().warning(type_.source.loc, "terrain " + id() + ": Delaunay type " + std::to_string(t) +
                                                  " is not one of SLF_TERRAIN_DELAUNAY_*; using DIVIDE_AND_CONQUER");
      t = 3;
    }
    nodes::DelaunayResult r =
        nodes::delaunay(xy, static_cast<nodes::DelaunayType>(t), accuracy_of(accuracy_), random_.as_bool(), mesh_);
    report_once(ctx.diags(), loc(), "terrain " + id(), r.warnings, false);
    report_once(ctx.diags(), loc(), "terrain " + id(), r.errors, true);
    if (r.inconsistent && ctx.diags().once(id() + ":inconsistent"))
      ctx.diags().warning(accuracy_.source.loc, "terrain " + id() +
                                                    ": SLF_FLOAT_NAIVE predicates contradicted each other; the "
                                                    "triangulation may be wrong (use SLF_FLOAT)");
  }

  // Voronoi of the sites, drawn in the XY plane just under the terrain: as the dual of
  // a triangulation (lines), or as per-site cones/planes resolved by the depth buffer.
  void build_voronoi(RefreshContext& ctx, const std::vector<glm::dvec2>& xy, const std::vector<glm::dvec3>& pts) {
    int v = voronoi_.as_int();
    clear_overlay(out_.overlays, OverlayKind::Voronoi);
    out_.surfaces.clear();
    if (v <= 0 || xy.empty()) return;
    double zmin = 1e300, zmax = -1e300;
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::dvec3& p : pts) {
      zmin = std::min(zmin, p.z);
      zmax = std::max(zmax, p.z);
      lo = glm::min(lo, glm::dvec2(p));
      hi = glm::max(hi, glm::dvec2(p));
    }
    double extent = std::max({hi.x - lo.x, hi.y - lo.y, zmax - zmin, 1e-9});
    double zbase = zmin - 0.02 * extent;
    voronoi_plane_z_ = zbase;
    if (v >= 1 && v <= 3) {
      const qe::Mesh* dt = &mesh_;
      qe::Mesh other;
      if (v != 1) {  // the dual of the triangulation that algorithm builds
        auto type = v == 2 ? nodes::DelaunayType::DivideAndConquer : nodes::DelaunayType::DivideAndConquerAlternating;
        nodes::delaunay(xy, type, accuracy_of(accuracy_), random_.as_bool(), other);
        dt = &other;
      }
      qe::Mesh flat = *dt;
      for (size_t i = 0; i < flat.vertex_count() && i < xy.size(); ++i) flat.position[i] = glm::dvec3(xy[i], 0.0);
      nodes::VoronoiDiagram vd = nodes::voronoi_from_delaunay(flat, accuracy_of(accuracy_));
      Overlay o;
      o.kind = OverlayKind::Voronoi;
      o.lines.color = glm::vec4(0.2f, 0.85f, 1.0f, 1.0f);
      o.lines.width_px = 2.0f;
      for (const nodes::VoronoiEdge& e : vd.edges) {
        o.lines.points.emplace_back(static_cast<float>(e.a.x), static_cast<float>(e.a.y), static_cast<float>(zbase));
        o.lines.points.emplace_back(static_cast<float>(e.b.x), static_cast<float>(e.b.y), static_cast<float>(zbase));
      }
      set_overlay(out_.overlays, std::move(o));
      return;
    }
    if (v == 4 || v == 5) {
      // Distinct sites only (duplicates would fight in the depth buffer).
      std::vector<glm::dvec2> sites;
      for (size_t i = 0; i < xy.size(); ++i)
        if (i < mesh_.vertex_count() && mesh_.vertex_edge(static_cast<qe::Index>(i)) != qe::kNone) sites.push_back(xy[i]);
      if (sites.empty()) sites = xy;
      glm::dvec2 margin = 0.1 * glm::dvec2(std::max(hi.x - lo.x, 1e-9), std::max(hi.y - lo.y, 1e-9));
      nodes::SiteSurfaces ss = v == 4 ? nodes::voronoi_cones(sites, lo - margin, hi + margin)
                                      : nodes::voronoi_planes(sites, lo - margin, hi + margin);
      // Flatten the surfaces into a thin layer under the terrain: seen from above, the
      // highest surface (the nearest site) is the one in front.
      float zr = 0.0f;
      for (const glm::vec3& p : ss.positions) zr = std::max(zr, std::abs(p.z));
      float k = zr > 0 ? static_cast<float>(0.01 * extent) / zr : 0.0f;
      ExtraSurface es;
      es.kind = OverlayKind::Voronoi;
      MeshBuffers& b = es.buffers;
      b.id = new_buffer_id();
      b.topology_version = b.geometry_version = 1;
      for (size_t i = 0; i < ss.positions.size(); ++i) {
        glm::vec3 p = ss.positions[i];
        b.positions.emplace_back(p.x + static_cast<float>(ss.origin.x), p.y + static_cast<float>(ss.origin.y),
                                 static_cast<float>(zbase) + k * p.z);
        b.normals.emplace_back(0.0f, 0.0f, 1.0f);
        b.colors.emplace_back(ss.colors[i], 1.0f);
      }
      b.triangles = ss.triangles;
      b.bbox_min = glm::vec3(lo - margin, zbase - 0.01 * extent);
      b.bbox_max = glm::vec3(hi + margin, zbase);
      out_.surfaces.push_back(std::move(es));
      return;
    }
    if (ctx.diags().once(id() + ":vtype:" + std::to_string(v)))
      ctx.diags().warning(voronoi_.source.loc, "terrain " + id() + ": Voronoi type " + std::to_string(v) +
                                                   " is not one of SLF_VORONOI_*; nothing drawn");
  }

  PointList points_;
  Slot type_, voronoi_, accuracy_, random_, drawdelaunay_, drawvertices_;
  qe::Mesh mesh_;
  MeshPublisher publisher_;
  std::vector<glm::dvec2> last_xy_;
  double voronoi_plane_z_ = 0.0;
  uint64_t topo_sig_ = 0, geom_sig_ = 0, view_sig_ = 0, repairs_ = 0, rebuilds_ = 0;
};

template <class T>
std::unique_ptr<Node> make(const slf::Statement& st, Diagnostics& d) {
  return std::make_unique<T>(st, d);
}

}  // namespace

std::unique_ptr<Node> make_convexhull_node(const slf::Statement& st, Diagnostics& d) { return make<ConvexHullNode>(st, d); }
std::unique_ptr<Node> make_terrain_node(const slf::Statement& st, Diagnostics& d) { return make<TerrainNode>(st, d); }

}  // namespace slv::scene
