// Moving points: keep the old connectivity when it is still a triangulation of the
// new positions, and restore the Delaunay property by Lawson flips (each flip fixes
// one edge; for small motions only a few edges change, so this is far cheaper than a
// rebuild). The mesh stays untouched when a triangle inverted or degenerated, the
// boundary stopped being convex, or duplicates exist (their merging may change).
#include <cmath>

#include "nodes/delaunay/dt_internal.h"

namespace slv::nodes {
namespace {

template <geom::Accuracy A>
bool repair(qe::Mesh& mesh, const std::vector<glm::dvec2>& p, RepairStats* stats) {
  dt::Geo<A> g{p.data()};
  if (mesh.facet_count() == 0) return false;
  for (qe::Index v = 0; v < mesh.vertex_count(); ++v)
    if (mesh.vertex_edge(v) == qe::kNone) return false;
  for (qe::Index f = 0; f < mesh.face_count(); ++f) {
    const qe::QEdge e = mesh.face_edge(f);
    if (e == qe::kNone) continue;
    if (!mesh.is_hole(f)) {
      if (mesh.lnext(mesh.lnext(mesh.lnext(e))) != e) return false;
      if (!g.ccw(mesh.org(e), mesh.dest(e), mesh.dest(mesh.lnext(e)))) return false;
    } else {
      // The outer boundary, hole on the left: convex means no left turn.
      qe::QEdge q = e;
      do {
        const qe::QEdge r = mesh.lnext(q);
        if (g.orient(mesh.org(q), mesh.dest(q), mesh.dest(r)) > 0) return false;
        q = r;
      } while (q != e);
    }
  }
  for (qe::Index v = 0; v < mesh.vertex_count(); ++v) {
    mesh.position[v].x = p[v].x;
    mesh.position[v].y = p[v].y;
  }
  std::vector<qe::QEdge> stack;
  stack.reserve(mesh.edge_capacity());
  for (qe::Index ed = 0; ed < mesh.edge_capacity(); ++ed)
    if (mesh.edge_alive(ed)) stack.push_back(qe::primal(ed));
  size_t flips = 0;
  const bool ok = dt::lawson_flips(mesh, g, stack, 64 * mesh.edge_count() + 1024, flips);
  if (stats) {
    stats->flips = flips;
    stats->rebuilt = false;
  }
  return ok;
}

}  // namespace

bool repair_by_flips(qe::Mesh& mesh, const std::vector<glm::dvec2>& new_pts,
                     geom::Accuracy acc, RepairStats* stats) {
  if (new_pts.size() != mesh.vertex_count()) return false;
  for (const auto& q : new_pts)
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) return false;
  if (acc == geom::Accuracy::FloatNaive) return repair<geom::Accuracy::FloatNaive>(mesh, new_pts, stats);
  return repair<geom::Accuracy::Float>(mesh, new_pts, stats);
}

}  // namespace slv::nodes
