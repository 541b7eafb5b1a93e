// CONVEX_HULL Delaunay type: lift each point to the paraboloid z = x^2 + y^2, take the
// 3D convex hull (the Quickhull core of the convexhull node), keep the facets that
// face down and project them back (Brown 1979; Edelsbrunner and Seidel 1986).
//
// The lifted z is never rounded into a decision: orient3d of four lifted points is
// algebraically -incircle of the planar points (subtracting the lifted d from the
// other three leaves |a-d|^2 plus terms linear in the other columns), so the hull is
// driven by the exact planar incircle. The double lifted coordinates only steer
// heuristics (which conflict point is farthest).
#include <algorithm>
#include <cmath>

#include "algorithms/delaunay/dt_internal.h"
#include "algorithms/hull/quickhull_core.h"
#include "algorithms/hull/triangle_mesh.h"

namespace slv::algo::dt {
namespace {

template <geom::Accuracy A>
struct LiftGeo {
  static constexpr bool kPlaneFilter = false;  // orient is incircle, not of pos()
  static constexpr bool kNaive = A == geom::Accuracy::FloatNaive;
  const std::vector<glm::dvec2>& p;  // the distinct points, contiguous
  size_t size() const { return p.size(); }
  glm::dvec3 pos(uint32_t i) const {
    const glm::dvec2& q = p[i];
    return {q.x, q.y, q.x * q.x + q.y * q.y};
  }
  int orient(uint32_t a, uint32_t b, uint32_t c, uint32_t d) const {
    return -geom::incircle_t<A>(p[a], p[b], p[c], p[d]);
  }
  // Three distinct points on the paraboloid are never collinear.
  bool collinear(uint32_t a, uint32_t b, uint32_t c) const { return a == b || b == c || a == c; }
};

}  // namespace

template <geom::Accuracy A>
void lifted_hull(Job& job, qe::Mesh& out) {
  const auto& pts = *job.pts;
  std::vector<glm::dvec2> local(job.distinct.size());
  for (size_t i = 0; i < local.size(); ++i) local[i] = pts[job.distinct[i]];
  LiftGeo<A> geo{local};
  quickhull::Result qh = quickhull::Quickhull<LiftGeo<A>>(geo, 0x5eedULL).run();
  if (qh.inconsistent) job.inconsistent("lifted hull horizon");
  Geo<A> g{pts.data()};
  TriangleAdjacency adj;
  if (qh.shape == quickhull::Shape::Polygon) {
    // All points on one circle (collinear input was handled before): every distinct
    // point is a corner of their convex polygon; any triangulation is Delaunay. Fan.
    std::vector<uint32_t> poly;
    for (uint32_t i : job.distinct)
      if (job.on_hull[i]) poly.push_back(i);
    // Counter-clockwise order: sort by angle around the centroid.
    glm::dvec2 c{0, 0};
    for (uint32_t i : poly) c += pts[i];
    c /= double(poly.size());
    std::sort(poly.begin(), poly.end(), [&](uint32_t a, uint32_t b) {
      return std::atan2(pts[a].y - c.y, pts[a].x - c.x) < std::atan2(pts[b].y - c.y, pts[b].x - c.x);
    });
    const uint32_t k = uint32_t(poly.size());
    for (uint32_t i = 1; i + 1 < k; ++i) {
      adj.v.push_back({poly[0], poly[i], poly[i + 1]});
      adj.nbr.push_back({i == 1 ? qe::kNone : i - 2, qe::kNone, i + 2 < k ? i : qe::kNone});
    }
    triangles_to_mesh(adj, out);
    return;
  }
  if (qh.shape != quickhull::Shape::Polyhedron) return;
  // Lower facets: clockwise seen from above (their outward normal points down).
  const size_t nt = qh.tris.v.size();
  std::vector<uint32_t> lower(nt, qe::kNone);
  uint32_t k = 0;
  for (size_t t = 0; t < nt; ++t) {
    const auto& v = qh.tris.v[t];
    if (g.orient(job.distinct[v[0]], job.distinct[v[1]], job.distinct[v[2]]) < 0) lower[t] = k++;
  }
  adj.v.resize(k);
  adj.nbr.resize(k);
  for (size_t t = 0; t < nt; ++t) {
    if (lower[t] == qe::kNone) continue;
    const auto& v = qh.tris.v[t];
    const auto& n = qh.tris.nbr[t];
    // Reversed: (v0, v2, v1); its edges are the reverses of edges 2, 1, 0.
    adj.v[lower[t]] = {job.distinct[v[0]], job.distinct[v[2]], job.distinct[v[1]]};
    adj.nbr[lower[t]] = {lower[n[2]], lower[n[1]], lower[n[0]]};
  }
  triangles_to_mesh(adj, out);
}

template void lifted_hull<geom::Accuracy::FloatNaive>(Job&, qe::Mesh&);
template void lifted_hull<geom::Accuracy::Float>(Job&, qe::Mesh&);

}  // namespace slv::algo::dt
