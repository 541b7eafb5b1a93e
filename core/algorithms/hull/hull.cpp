#include "algorithms/hull/hull.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "geom/predicates_inline.h"
#include "algorithms/hull/flat_vertices.h"
#include "algorithms/hull/quickhull_core.h"
#include "algorithms/hull/triangle_mesh.h"

namespace slv::algo {
namespace {

using geom::Accuracy;

template <Accuracy A>
struct SpaceGeo {
  static constexpr bool kPlaneFilter = true;
  static constexpr bool kNaive = A == Accuracy::FloatNaive;
  const std::vector<glm::dvec3>& p;
  size_t size() const { return p.size(); }
  const glm::dvec3& pos(uint32_t i) const { return p[i]; }
  int orient(uint32_t a, uint32_t b, uint32_t c, uint32_t d) const {
    return geom::orient3d_t<A>(p[a], p[b], p[c], p[d]);
  }
  bool collinear(uint32_t a, uint32_t b, uint32_t c) const { return geom::collinear3d_t<A>(p[a], p[b], p[c]); }
};

template <Accuracy A>
quickhull::Result run_hull(const std::vector<glm::dvec3>& pts, uint64_t seed) {
  SpaceGeo<A> geo{pts};
  return quickhull::Quickhull<SpaceGeo<A>>(geo, seed).run();
}

// All points in one plane (through a, b, c): Andrew's monotone chain in the projection
// that drops the dominant axis of the normal. Dropping a coordinate is exact, so the
// projected orient2d signs are the exact in-plane orientations (up to one global sign).
template <Accuracy A>
std::vector<uint32_t> planar_hull(const std::vector<glm::dvec3>& pts, uint32_t a,
                                  uint32_t b, uint32_t c, bool& flip) {
  const glm::dvec3 nrm = glm::cross(pts[b] - pts[a], pts[c] - pts[a]);
  const glm::dvec3 an = glm::abs(nrm);
  const int drop = an.x >= an.y && an.x >= an.z ? 0 : (an.y >= an.z ? 1 : 2);
  auto proj = [&](uint32_t i) {
    const glm::dvec3& q = pts[i];
    return drop == 0 ? glm::dvec2{q.y, q.z} : drop == 1 ? glm::dvec2{q.z, q.x}
                                                        : glm::dvec2{q.x, q.y};
  };
  // The projection keeps orientation when the dropped normal component is positive.
  flip = (drop == 0 ? nrm.x : drop == 1 ? nrm.y : nrm.z) < 0;
  std::vector<uint32_t> idx(pts.size());
  for (uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](uint32_t i, uint32_t j) {
    const glm::dvec2 p = proj(i), q = proj(j);
    return p.x < q.x || (p.x == q.x && p.y < q.y);
  });
  idx.erase(std::unique(idx.begin(), idx.end(),
                        [&](uint32_t i, uint32_t j) { return proj(i) == proj(j); }),
            idx.end());
  std::vector<uint32_t> h(2 * idx.size());
  size_t k = 0;
  for (size_t i = 0; i < idx.size(); ++i) {
    while (k >= 2 && geom::orient2d_t<A>(proj(h[k - 2]), proj(h[k - 1]), proj(idx[i])) <= 0) --k;
    h[k++] = idx[i];
  }
  for (size_t i = idx.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && geom::orient2d_t<A>(proj(h[k - 2]), proj(h[k - 1]), proj(idx[i])) <= 0) --k;
    h[k++] = idx[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;  // counter-clockwise in the projection
}

// nbr[t][i]: the triangle across v[t][i] -> v[t][i+1] (the one with the reverse edge).
std::vector<std::array<uint32_t, 3>> triangle_neighbours(const std::vector<std::array<uint32_t, 3>>& v) {
  struct Half {
    uint64_t key;  // (from, to)
    uint32_t t;
    int i;
    bool operator<(const Half& o) const { return key < o.key; }
  };
  std::vector<Half> halves;
  halves.reserve(3 * v.size());
  for (uint32_t t = 0; t < v.size(); ++t)
    for (int i = 0; i < 3; ++i) halves.push_back({(uint64_t(v[t][i]) << 32) | v[t][(i + 1) % 3], t, i});
  std::sort(halves.begin(), halves.end());
  std::vector<std::array<uint32_t, 3>> nbr(v.size(), {qe::kNone, qe::kNone, qe::kNone});
  for (const Half& h : halves) {
    const uint64_t rev = (h.key << 32) | (h.key >> 32);
    const auto it = std::lower_bound(halves.begin(), halves.end(), Half{rev, 0, 0});
    if (it != halves.end() && it->key == rev) nbr[h.t][h.i] = it->t;
  }
  return nbr;
}

}  // namespace

HullResult convex_hull(const std::vector<glm::dvec3>& pts, Accuracy acc, qe::Mesh& out,
                       const HullOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  HullResult res;
  res.stats.input_points = pts.size();
  out.clear();
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y) || !std::isfinite(pts[i].z)) {
      res.ok = false;
      res.errors.push_back("convexhull: point " + std::to_string(i) +
                           " has a non-finite coordinate");
      return res;
    }
  }
  quickhull::Result qh;
  switch (acc) {
    case Accuracy::FloatNaive: qh = run_hull<Accuracy::FloatNaive>(pts, options.seed); break;
    default: qh = run_hull<Accuracy::Float>(pts, options.seed); break;
  }
  res.stats.iterations = qh.iterations;
  res.stats.orient_tests = qh.orient_tests;
  res.stats.seeded = qh.seeded;
  res.inconsistent = qh.inconsistent;
  if (qh.inconsistent)
    res.warnings.push_back(
        "convexhull: FLOAT_NAIVE predicates contradicted each other (the horizon was not "
        "a simple cycle); the hull stopped early and may miss points: use SLF_FLOAT");

  auto add_vertices = [&](const std::vector<uint32_t>& used) {
    // The distinct ids in increasing order, by marking (sorting all the corner ids of
    // a large hull took a noticeable share of its time).
    std::vector<uint8_t> mark(pts.size(), 0);
    for (uint32_t i : used) mark[i] = 1;
    std::vector<uint32_t> ids;
    for (uint32_t i = 0; i < pts.size(); ++i)
      if (mark[i]) ids.push_back(i);
    res.vertex_input = ids;
    std::vector<uint32_t> local(pts.size(), qe::kNone);
    out.reserve(ids.size(), 3 * ids.size(), 2 * ids.size());
    for (uint32_t i = 0; i < ids.size(); ++i) {
      local[ids[i]] = i;
      out.add_vertex(pts[ids[i]]);
    }
    return local;
  };

  switch (qh.shape) {
    case quickhull::Shape::Empty:
      res.shape = HullShape::Empty;
      res.warnings.push_back("convexhull: no points");
      out.rebuild_faces([](qe::QEdge) { return true; });
      break;
    case quickhull::Shape::Point:
      res.shape = HullShape::Point;
      add_vertices({qh.simplex[0]});
      res.warnings.push_back("convexhull: all points coincide: the hull is one point");
      out.rebuild_faces([](qe::QEdge) { return true; });
      break;
    case quickhull::Shape::Segment: {
      res.shape = HullShape::Segment;
      auto local = add_vertices({qh.simplex[0], qh.simplex[1]});
      const qe::QEdge e = out.make_edge();
      out.set_org(e, local[qh.simplex[0]]);
      out.set_dest(e, local[qh.simplex[1]]);
      out.rebuild_faces([](qe::QEdge) { return true; });
      res.warnings.push_back("convexhull: all points are collinear: the hull is a segment");
      break;
    }
    case quickhull::Shape::Polygon: {
      res.shape = HullShape::Polygon;
      bool flip = false;
      std::vector<uint32_t> poly =
          acc == Accuracy::FloatNaive
              ? planar_hull<Accuracy::FloatNaive>(pts, qh.simplex[0], qh.simplex[1], qh.simplex[2], flip)
              : planar_hull<Accuracy::Float>(pts, qh.simplex[0], qh.simplex[1], qh.simplex[2], flip);
      if (flip) std::reverse(poly.begin(), poly.end());
      auto local = add_vertices(poly);
      // A loop of edges with the polygon on the left of each (normal = that of a, b, c)
      // and a second facet on the right: two facets back to back.
      const size_t k = poly.size();
      std::vector<qe::QEdge> loop(k);
      for (size_t i = 0; i < k; ++i) {
        loop[i] = out.make_edge();
        out.set_org(loop[i], local[poly[i]]);
        out.set_dest(loop[i], local[poly[(i + 1) % k]]);
      }
      // At vertex i+1: edges sym(loop[i]) and loop[i+1].
      for (size_t i = 0; i < k; ++i) out.splice(qe::sym(loop[i]), loop[(i + 1) % k]);
      out.rebuild_faces([](qe::QEdge) { return false; });
      res.warnings.push_back("convexhull: all points are coplanar: the hull is a flat "
                             "polygon of " + std::to_string(k) +
                             " vertices, drawn two-sided");
      break;
    }
    case quickhull::Shape::Polyhedron: {
      res.shape = HullShape::Polyhedron;
      // Vertices that ended up inside a flat region or a straight hull edge go (exact
      // tests; FLOAT_NAIVE keeps them: its signs could contradict the re-triangulation).
      if (acc != Accuracy::FloatNaive) {
        res.stats.flat_vertices_removed = hull::remove_flat_vertices(pts, qh.tris.v, qh.tris.nbr);
        if (res.stats.flat_vertices_removed) qh.tris.nbr = triangle_neighbours(qh.tris.v);
      }
      std::vector<uint32_t> ids;
      ids.reserve(3 * qh.tris.v.size());
      for (const auto& t : qh.tris.v) ids.insert(ids.end(), t.begin(), t.end());
      auto local = add_vertices(ids);
      TriangleAdjacency adj;
      adj.v.resize(qh.tris.v.size());
      for (size_t t = 0; t < qh.tris.v.size(); ++t)
        for (int i = 0; i < 3; ++i) adj.v[t][i] = local[qh.tris.v[t][i]];
      adj.nbr = std::move(qh.tris.nbr);
      triangles_to_mesh(adj, out);
      break;
    }
  }
  res.stats.hull_vertices = res.vertex_input.size();
  res.stats.facets = out.facet_count();
  res.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace slv::algo
