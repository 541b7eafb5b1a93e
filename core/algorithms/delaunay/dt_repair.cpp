// Moving points: keep the old connectivity when it is still a triangulation of the
// new positions, and restore the Delaunay property by Lawson flips (each flip fixes
// one edge; for small motions only a few edges change, so this is far cheaper than a
// rebuild). A boundary that became concave is closed with ear triangles first. The
// mesh stays untouched when a triangle inverted or degenerated, a concave boundary
// corner cannot be closed, or duplicates exist (their merging may change).
#include <cmath>

#include "algorithms/delaunay/dt_internal.h"

namespace slv::algo {
namespace {

// Points on the boundary may have moved so that the boundary is no longer convex
// (a hull vertex moved inwards, or a neighbour outwards). Each concave corner
// a -> b -> c of the outer face (hole on the left, so concave means a left turn) is
// closed with the triangle (a, b, c) when no boundary vertex lies in it, until the
// boundary is convex again: the triangulation then covers the new convex hull.
// Returns false when a concave corner cannot be closed that way.
template <geom::Accuracy A>
bool convexify_boundary(qe::Mesh& mesh, const dt::Geo<A>& g, qe::Index hole,
                        std::vector<qe::QEdge>& suspects, size_t& ears) {
  size_t cap = 4 * mesh.vertex_count() + 16;
  std::vector<qe::QEdge> ring;
  bool changed = true;
  while (changed) {
    changed = false;
    ring.clear();
    const qe::QEdge h0 = mesh.face_edge(hole);
    for (qe::QEdge q = h0;;) {
      ring.push_back(q);
      q = mesh.lnext(q);
      if (q == h0 || ring.size() > mesh.vertex_count() + 2) break;
    }
    for (size_t i = 0; i < ring.size() && !changed; ++i) {
      const qe::QEdge q = ring[i], r = mesh.lnext(q);
      const uint32_t a = mesh.org(q), b = mesh.dest(q), c = mesh.dest(r);
      if (g.orient(a, b, c) <= 0) continue;
      bool empty = true;
      for (qe::QEdge t : ring) {
        const uint32_t v = mesh.org(t);
        if (v == a || v == b || v == c) continue;
        if (g.orient(a, b, v) >= 0 && g.orient(b, c, v) >= 0 && g.orient(c, a, v) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      if (cap-- == 0 || ring.size() <= 3) return false;
      const qe::QEdge e = mesh.connect(r, q);  // c -> a; triangle (a, b, c) on its left
      mesh.set_left(qe::sym(e), hole);          // the outer face keeps a valid edge
      suspects.push_back(q);
      suspects.push_back(r);
      suspects.push_back(e);
      ++ears;
      changed = true;
    }
    if (!changed) {
      for (size_t i = 0; i < ring.size(); ++i)
        if (g.orient(mesh.org(ring[i]), mesh.dest(ring[i]), mesh.dest(mesh.lnext(ring[i]))) > 0)
          return false;  // concave and no empty ear: give up
    }
  }
  return true;
}

template <geom::Accuracy A>
bool repair(qe::Mesh& mesh, const std::vector<glm::dvec2>& p, RepairStats* stats) {
  dt::Geo<A> g{p.data()};
  if (mesh.facet_count() == 0) return false;
  for (qe::Index v = 0; v < mesh.vertex_count(); ++v)
    if (mesh.vertex_edge(v) == qe::kNone) return false;
  qe::Index hole = qe::kNone;
  bool concave = false;
  for (qe::Index f = 0; f < mesh.face_count(); ++f) {
    const qe::QEdge e = mesh.face_edge(f);
    if (e == qe::kNone) continue;
    if (!mesh.is_hole(f)) {
      if (mesh.lnext(mesh.lnext(mesh.lnext(e))) != e) return false;
      if (!g.ccw(mesh.org(e), mesh.dest(e), mesh.dest(mesh.lnext(e)))) return false;
    } else {
      if (hole != qe::kNone) return false;  // one outer boundary only
      hole = f;
      qe::QEdge q = e;
      do {
        const qe::QEdge r = mesh.lnext(q);
        if (g.orient(mesh.org(q), mesh.dest(q), mesh.dest(r)) > 0) concave = true;
        q = r;
      } while (q != e);
    }
  }
  if (hole == qe::kNone) return false;
  std::vector<qe::QEdge> stack;
  size_t ears = 0;
  if (concave) {
    qe::Mesh backup = mesh;
    if (!convexify_boundary(mesh, g, hole, stack, ears)) {
      mesh = std::move(backup);
      return false;
    }
    dt::make_faces(mesh, g);
  }
  for (qe::Index v = 0; v < mesh.vertex_count(); ++v) {
    mesh.position[v].x = p[v].x;
    mesh.position[v].y = p[v].y;
  }
  stack.reserve(mesh.edge_capacity());
  for (qe::Index ed = 0; ed < mesh.edge_capacity(); ++ed)
    if (mesh.edge_alive(ed)) stack.push_back(qe::primal(ed));
  size_t flips = 0;
  const bool ok = dt::lawson_flips(mesh, g, stack, 64 * mesh.edge_count() + 1024, flips);
  if (stats) {
    stats->flips = flips;
    stats->ears = ears;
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

}  // namespace slv::algo
