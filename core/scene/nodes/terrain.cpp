#include "scene/nodes/terrain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>

#include "algorithms/delaunay/delaunay.h"
#include "algorithms/delaunay/site_surfaces.h"
#include "algorithms/delaunay/voronoi.h"
#include "draw/facet_buffers.h"
#include "scene/fields.h"
#include "scene/mesh_output.h"

namespace slv::scene {

TerrainNode::TerrainNode(const slf::Statement& st, Diagnostics& d) : GeometryNode(NodeKind::Terrain, st, d) {
  if (!st.positional.empty()) points_.ids = list_words(st.positional[0]);
}

void TerrainNode::resolve(Scene& s, Diagnostics& d) { points_.resolve(s, "terrain " + id(), loc(), d); }

geom::Accuracy TerrainNode::accuracy() const {
  return fields_.flag<geom::Accuracy>("accuracy");
}

void TerrainNode::add_inputs(RefreshContext&, InputSignatures& in) {
  in.topology = mix(in.topology, points_.identity_sig());
  in.geometry = mix(in.geometry, points_.position_sig());
}

void TerrainNode::read_points() {
  pts_ = points_.positions();
  xy_.clear();
  xy_.reserve(pts_.size());
  for (const glm::dvec3& p : pts_) xy_.emplace_back(p.x, p.y);
}

// The triangulation is in XY; the heights come back from the points.
void TerrainNode::lift() {
  for (size_t i = 0; i < pts_.size() && i < mesh_.vertex_count(); ++i) mesh_.position[i] = pts_[i];
  last_xy_ = xy_;
}

void TerrainNode::triangulate(RefreshContext& ctx) {
  const auto type = fields_.flag<algo::DelaunayType>("type");
  warn_if_quadratic(ctx, type);
  algo::DelaunayResult r = algo::delaunay(xy_, type, accuracy(), fields_.scalar("random").as_bool(), mesh_);
  report_messages(ctx.diags(), *this, r.warnings, r.errors);
  // What the chosen algorithm did: the types (and the random order) give the same
  // triangulation, and differ in this work (spec: "a great effect on the running time").
  set_extra(stats_, "delaunay_flips", static_cast<double>(r.stats.flips));
  set_extra(stats_, "delaunay_walk_steps", static_cast<double>(r.stats.walk_steps));
  if (r.inconsistent && ctx.diags().once(id() + ":inconsistent"))
    ctx.diags().warning(fields_.scalar("accuracy").source.loc,
                        "terrain " + id() +
                            ": SLF_FLOAT_NAIVE predicates contradicted each other; the triangulation may be wrong "
                            "(use SLF_FLOAT)");
}

// Exhaustive location visits every triangle for every point: minutes on inputs the
// other types take in a fraction of a second. Said before it starts (the progress bar
// then shows it and Esc cancels it), once per node and size.
void TerrainNode::warn_if_quadratic(RefreshContext& ctx, algo::DelaunayType type) {
  constexpr size_t kQuadraticWarnPoints = 20000;
  const size_t n = xy_.size();
  if (type != algo::DelaunayType::IncrementalSlow || n < kQuadraticWarnPoints) return;
  if (!ctx.diags().once(id() + ":quadratic:" + std::to_string(n))) return;
  // Measured on the 2-core test machine: 10 to 40 ns per point pair (its load varies).
  const double seconds = 2e-8 * double(n) * double(n);
  char est[64];
  std::snprintf(est, sizeof est, "%.0f", seconds);
  ctx.diags().warning(fields_.scalar("type").source.loc,
                      "terrain " + id() + ": SLF_TERRAIN_DELAUNAY_INCREMENTAL_SLOW tests every triangle for each of the " +
                          std::to_string(n) + " points (quadratic: about " + est +
                          " s here); Esc cancels it; SLF_TERRAIN_DELAUNAY_INCREMENTAL is the same with walking location");
}

void TerrainNode::evaluate_topology(RefreshContext& ctx) {
  read_points();
  triangulate(ctx);
  lift();
}

bool TerrainNode::evaluate_geometry(RefreshContext& ctx) {
  read_points();
  bool topology = false;
  if (xy_ != last_xy_) {  // only heights moved: the triangulation stands
    algo::RepairStats rs;
    if (algo::repair_by_flips(mesh_, xy_, accuracy(), &rs)) {
      set_extra(stats_, "delaunay_flip_repairs", static_cast<double>(++repairs_));
      set_extra(stats_, "delaunay_repair_flips", static_cast<double>(rs.flips));
      topology = rs.topology_changed();
    } else {
      triangulate(ctx);
      set_extra(stats_, "delaunay_rebuilds", static_cast<double>(++rebuilds_));
      topology = true;
    }
  }
  lift();
  return topology;
}

void TerrainNode::evaluate_view(RefreshContext&) {
  if (pts_.empty()) read_points();
  out_.draw_surface = fields_.scalar("drawdelaunay").as_bool();
  build_voronoi(xy_, pts_);
  if (fields_.scalar("drawvertices").as_bool()) {
    // Without the terrain surface the sites belong with the diagram in the plane.
    std::vector<glm::dvec3> where = pts_;
    if (!out_.draw_surface && fields_.flag<slf::VoronoiType>("voronoi") != slf::VoronoiType::Off)
      for (glm::dvec3& p : where) p.z = voronoi_plane_z_;
    set_overlay(out_.overlays, sites_overlay(where));
  } else {
    clear_overlay(out_.overlays, OverlayKind::Sites);
  }
}

// Voronoi of the sites, drawn in the XY plane just under the terrain: as the dual of
// a triangulation (lines), or as per-site cones/planes resolved by the depth buffer.
void TerrainNode::build_voronoi(const std::vector<glm::dvec2>& xy, const std::vector<glm::dvec3>& pts) {
  const auto v = static_cast<int>(fields_.flag<slf::VoronoiType>("voronoi"));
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
      auto type = v == 2 ? algo::DelaunayType::DivideAndConquer : algo::DelaunayType::DivideAndConquerAlternating;
      algo::delaunay(xy, type, accuracy(), fields_.scalar("random").as_bool(), other);
      dt = &other;
    }
    qe::Mesh flat = *dt;
    for (size_t i = 0; i < flat.vertex_count() && i < xy.size(); ++i) flat.position[i] = glm::dvec3(xy[i], 0.0);
    algo::VoronoiDiagram vd = algo::voronoi_from_delaunay(flat, accuracy());
    Overlay o;
    o.kind = OverlayKind::Voronoi;
    o.lines.color = glm::vec4(0.2f, 0.85f, 1.0f, 1.0f);
    o.lines.width_px = 2.0f;
    for (const algo::VoronoiEdge& e : vd.edges) {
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
    algo::SiteSurfaces ss = v == 4 ? algo::voronoi_cones(sites, lo - margin, hi + margin)
                                    : algo::voronoi_planes(sites, lo - margin, hi + margin);
    // Flatten the surfaces into a thin layer under the terrain: seen from above, the
    // highest surface (the nearest site) is the one in front.
    float zr = 0.0f;
    for (const glm::vec3& p : ss.positions) zr = std::max(zr, std::abs(p.z));
    float k = zr > 0 ? static_cast<float>(0.01 * extent) / zr : 0.0f;
    ExtraSurface es;
    es.kind = OverlayKind::Voronoi;
    MeshBuffers& b = es.buffers;
    b.id = draw::new_buffer_id();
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
}


}  // namespace slv::scene
