#include "algorithms/hull/triangle_mesh.h"

namespace slv::algo {

size_t triangles_to_mesh(const TriangleAdjacency& tris, qe::Mesh& out) {
  using qe::kNone;
  using qe::QEdge;
  const size_t nt = tris.v.size();
  // he[3t+i]: the quarter-edge running v[t][i] -> v[t][i+1] with triangle t on its left.
  std::vector<QEdge> he(3 * nt, kNone);
  for (size_t t = 0; t < nt; ++t) {
    for (int i = 0; i < 3; ++i) {
      if (he[3 * t + i] != kNone) continue;
      const uint32_t a = tris.v[t][i], b = tris.v[t][(i + 1) % 3];
      const QEdge e = out.make_edge();
      out.set_org(e, a);
      out.set_dest(e, b);
      he[3 * t + i] = e;
      const uint32_t u = tris.nbr[t][i];
      if (u == kNone) continue;
      for (int j = 0; j < 3; ++j)
        if (tris.v[u][j] == b && tris.v[u][(j + 1) % 3] == a) he[3 * u + j] = qe::sym(e);
    }
  }
  // Around vertex v = v[t][i], counter-clockwise: v -> v[t][i+1], then v -> v[t][i+2]
  // (the reverse of edge i+2 of t), which is edge j of the triangle across edge i+2.
  std::vector<uint8_t> done(3 * nt, 0);
  auto ccw_next = [&](size_t t, int i, size_t& nt_out, int& ni_out) {
    const size_t u = tris.nbr[t][(i + 2) % 3];
    if (u == kNone) return false;
    const uint32_t v = tris.v[t][i];
    for (int j = 0; j < 3; ++j)
      if (tris.v[u][j] == v) { nt_out = u; ni_out = j; return true; }
    return false;
  };
  auto cw_prev = [&](size_t t, int i, size_t& pt, int& pi) {
    const size_t u = tris.nbr[t][i];
    if (u == kNone) return false;
    const uint32_t v = tris.v[t][i];
    for (int j = 0; j < 3; ++j)
      if (tris.v[u][j] == v) { pt = u; pi = j; return true; }
    return false;
  };
  for (size_t t0 = 0; t0 < nt; ++t0) {
    for (int i0 = 0; i0 < 3; ++i0) {
      if (done[3 * t0 + i0]) continue;
      // Back up clockwise to the start of the fan (a boundary edge), or all the way
      // round (an interior vertex).
      size_t t = t0;
      int i = i0;
      for (size_t steps = 0; steps < 3 * nt; ++steps) {
        size_t pt; int pi;
        if (!cw_prev(t, i, pt, pi) || (pt == t0 && pi == i0)) break;
        t = pt; i = pi;
      }
      const size_t ts = t;
      const int is = i;
      // Walk counter-clockwise, splicing each edge into the ring after the previous.
      QEdge prev = he[3 * t + i];
      done[3 * t + i] = 1;
      while (true) {
        size_t nt2; int ni2;
        const QEdge last = qe::sym(he[3 * t + (i + 2) % 3]);  // v -> v[t][i+2]
        if (!ccw_next(t, i, nt2, ni2)) {
          // Boundary: the last edge of the fan has no triangle on its left.
          if (last != prev) out.splice(prev, last);
          break;
        }
        if (nt2 == ts && ni2 == is) break;  // closed the ring
        t = nt2; i = ni2;
        done[3 * t + i] = 1;
        const QEdge cur = he[3 * t + i];
        out.splice(prev, cur);
        prev = cur;
      }
    }
  }
  size_t facets = 0;
  // An orbit is a facet iff its quarter-edges are triangle sides he[3t+i]; the other
  // orbits are the boundary loops.
  std::vector<uint8_t> is_tri_edge(out.edge_capacity() * 2, 0);
  for (QEdge e : he) is_tri_edge[e >> 1] = 1;
  out.rebuild_faces([&](QEdge e) { return is_tri_edge[e >> 1] == 0; });
  for (size_t f = 0; f < out.face_count(); ++f) facets += !out.is_hole(f);
  return facets;
}

}  // namespace slv::algo
