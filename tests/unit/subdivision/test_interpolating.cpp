// Butterfly and Zorin: original vertices stay exactly where they are at every level;
// the regular 8- and 10-point stencils and Zorin's valence-3/4/5+ stencils checked as
// table weights; a regular planar triangulation is reproduced exactly (it stays
// planar and regular); symmetric inputs stay symmetric.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include <glm/glm.hpp>

#include "algorithms/subdivision/control_level.h"
#include "algorithms/subdivision/primal_scheme.h"
#include "algorithms/subdivision/subdivision.h"
#include "shapes.h"

namespace slv {
namespace {

using algo::BoundaryInterpolation;
using algo::Scheme;
using namespace algo::subdiv;

TEST(SubdivisionInterpolating, OriginalVerticesStayAtEveryLevel) {
  for (Scheme s : {Scheme::Triangle, Scheme::Butterfly, Scheme::Zorin}) {
    for (const auto& soup : {test::octahedron(), test::triangulated(test::torus(6, 5)), test::seed_tetrahedron(),
                             test::triangulated(test::open_grid(3))}) {
      const qe::Mesh control = test::to_mesh(soup);
      for (int l = 1; l <= 4; ++l) {
        algo::Subdivider d;
        d.rebuild(control, {s, l, BoundaryInterpolation::EdgeOnly});
        for (size_t v = 0; v < control.vertex_count(); ++v)
          ASSERT_EQ(d.result().position[v], control.position[v]) << algo::scheme_name(s) << " level " << l;
      }
    }
  }
}

// The weights of one child edge point, as parent -> weight.
std::map<uint32_t, double> edge_row(const qe::PolygonSoup& soup, std::unique_ptr<PrimalScheme> scheme, uint32_t a,
                                    uint32_t b) {
  ControlLevelReport rep;
  Level p = control_level(test::to_mesh(soup), BoundaryInterpolation::EdgeOnly, true, rep);
  build_incidence(p);
  Level c;
  StencilTable t;
  refine_primal(p, *scheme, c, t);
  const uint32_t e = p.find_edge(a, b);
  EXPECT_NE(e, kNoIndex);
  std::map<uint32_t, double> row;
  const uint32_t r = p.vertex_count + e;
  for (uint32_t k = t.offsets[r]; k < t.offsets[r + 1]; ++k)
    if (t.weight(r, k) != 0.0) row[t.indices[k]] += t.weight(r, k);
  return row;
}

// Grid vertex ids of regular_triangle_grid(n): id(i, j) = j (n + 1) + i; triangles
// (i,j)(i+1,j)(i,j+1) and (i+1,j)(i+1,j+1)(i,j+1).
uint32_t gid(int n, int i, int j) { return uint32_t(j * (n + 1) + i); }

TEST(SubdivisionInterpolating, ButterflyEightPointWeights) {
  const int n = 8;
  // The edge (4,4)-(5,4): its triangles are (4,4)(5,4)(4,5) and (5,3)... below it
  // (4,3)(5,3)... the lower triangle is (5,3)(5,4)(4,4)? In this grid the triangle
  // below the edge is (4,3)+(1,0)=(5,3),(5,4),(4,4): opposite vertices (4,5) and (5,3).
  const auto row = edge_row(test::regular_triangle_grid(n), make_butterfly(), gid(n, 4, 4), gid(n, 5, 4));
  std::map<uint32_t, double> want = {
      {gid(n, 4, 4), 0.5},      {gid(n, 5, 4), 0.5},      {gid(n, 4, 5), 0.125},    {gid(n, 5, 3), 0.125},
      {gid(n, 3, 5), -1.0 / 16}, {gid(n, 5, 5), -1.0 / 16}, {gid(n, 4, 3), -1.0 / 16}, {gid(n, 6, 3), -1.0 / 16}};
  ASSERT_EQ(row.size(), want.size());
  for (auto [v, w] : want) EXPECT_NEAR(row.at(v), w, 1e-15) << v;
}

TEST(SubdivisionInterpolating, ZorinTenPointWeights) {
  const int n = 10;
  const auto row = edge_row(test::regular_triangle_grid(n), make_zorin(), gid(n, 4, 4), gid(n, 5, 4));
  const double w = -1.0 / 64.0;  // kTenPointW
  std::map<uint32_t, double> want = {
      {gid(n, 4, 4), 0.5 - w},        {gid(n, 5, 4), 0.5 - w},        {gid(n, 4, 5), 0.125 + 2 * w},
      {gid(n, 5, 3), 0.125 + 2 * w},  {gid(n, 3, 5), -1.0 / 16 - w},  {gid(n, 5, 5), -1.0 / 16 - w},
      {gid(n, 4, 3), -1.0 / 16 - w},  {gid(n, 6, 3), -1.0 / 16 - w},  {gid(n, 3, 4), w},
      {gid(n, 6, 4), w}};
  ASSERT_EQ(row.size(), want.size());
  for (auto [v, wt] : want) EXPECT_NEAR(row.at(v), wt, 1e-15) << v;
}

// A fan of K triangles: the centre is interior with valence K, the ring is boundary,
// so the edge (centre, ring 0) takes Zorin's one-sided stencil at the centre.
qe::PolygonSoup triangle_fan(int K) {
  qe::PolygonSoup s;
  s.positions.push_back({0, 0, 0});
  for (int i = 0; i < K; ++i) {
    const double a = 2 * std::numbers::pi * i / K;
    s.positions.push_back({std::cos(a), std::sin(a), 0.0});
  }
  for (int i = 0; i < K; ++i) s.add_facet({0, uint32_t(1 + i), uint32_t(1 + (i + 1) % K)});
  return s;
}

TEST(SubdivisionInterpolating, ZorinExtraordinaryStencils) {
  for (int K : {3, 4, 5, 7, 9}) {
    SCOPED_TRACE("K = " + std::to_string(K));
    const auto row = edge_row(triangle_fan(K), make_zorin(), 0, 1);
    std::vector<double> s(K);
    if (K == 3) s = {5.0 / 12, -1.0 / 12, -1.0 / 12};
    else if (K == 4) s = {3.0 / 8, 0.0, -1.0 / 8, 0.0};
    else
      for (int j = 0; j < K; ++j)
        s[j] = (0.25 + std::cos(2 * std::numbers::pi * j / K) + 0.5 * std::cos(4 * std::numbers::pi * j / K)) / K;
    EXPECT_NEAR(row.at(0), 0.75, 1e-15);
    double sum = 0.0;
    for (auto [v, w] : row) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-14);
    for (int j = 0; j < K; ++j) {
      const uint32_t v = 1 + j;
      const double got = row.count(v) ? row.at(v) : 0.0;
      EXPECT_NEAR(got, s[j], 1e-15) << "ring " << j;  // symmetric, so either direction
    }
  }
}

TEST(SubdivisionInterpolating, RegularPlanarGridIsReproduced) {
  // The schemes reproduce linear functions, so on a regular planar grid (tilted out of
  // the xy plane) every new point is the edge midpoint, as in the linear split. The
  // boundary 4-point rule turns the grid's corners, so the check of positions keeps 2
  // control spacings away from the boundary; planarity holds everywhere.
  const int n = 8;
  qe::PolygonSoup soup = test::regular_triangle_grid(n);
  for (auto& p : soup.positions) p.z = 0.3 * p.x - 0.2 * p.y + 1.0;
  const qe::Mesh control = test::to_mesh(soup);
  algo::Subdivider linear;
  linear.rebuild(control, {Scheme::Triangle, 3, BoundaryInterpolation::EdgeOnly});
  for (Scheme s : {Scheme::Butterfly, Scheme::Zorin}) {
    algo::Subdivider d;
    d.rebuild(control, {s, 3, BoundaryInterpolation::EdgeOnly});
    ASSERT_EQ(d.result().vertex_count(), linear.result().vertex_count());
    size_t checked = 0;
    for (size_t i = 0; i < d.result().vertex_count(); ++i) {
      const glm::dvec3 p = d.result().position[i];
      EXPECT_NEAR(p.z, 0.3 * p.x - 0.2 * p.y + 1.0, 1e-12);
      const glm::dvec3 q = linear.result().position[i];
      const double gj = q.y / (std::sqrt(3.0) / 2), gi = q.x - 0.5 * gj;  // lattice coordinates
      if (gi < 2 || gj < 2 || gi > n - 2 || gj > n - 2) continue;
      ++checked;
      EXPECT_NEAR(glm::length(p - q), 0.0, 1e-12) << algo::scheme_name(s) << " at " << gi << ", " << gj;
    }
    EXPECT_GT(checked, 400u);
  }
}

TEST(SubdivisionInterpolating, SymmetricInputsStaySymmetric) {
  // The octahedron is symmetric under x -> -x and under swapping x and y.
  const qe::Mesh control = test::to_mesh(test::octahedron());
  for (int si = 0; si <= 6; ++si) {
    const Scheme s = static_cast<Scheme>(si);
    algo::Subdivider d;
    d.rebuild(control, {s, 3, BoundaryInterpolation::EdgeOnly});
    const auto& p = d.result().position;
    std::vector<glm::dvec3> mx(p), sw(p);
    for (auto& q : mx) q.x = -q.x;
    for (auto& q : sw) std::swap(q.x, q.y);
    std::string why;
    const double d1 = test::max_matched_distance(p, mx, 1e-3, &why);
    ASSERT_GE(d1, 0.0) << algo::scheme_name(s) << ": " << why;
    EXPECT_LE(d1, 1e-12) << algo::scheme_name(s);
    const double d2 = test::max_matched_distance(p, sw, 1e-3, &why);
    ASSERT_GE(d2, 0.0) << algo::scheme_name(s) << ": " << why;
    EXPECT_LE(d2, 1e-12) << algo::scheme_name(s);
  }
}

// Interpolating schemes grow past the control mesh, approximating ones shrink inside it
// (the seed's remark): the octahedron's refined points vs its |x|+|y|+|z| = 1 faces.
TEST(SubdivisionInterpolating, InterpolatingGrowApproximatingShrink) {
  const qe::Mesh control = test::to_mesh(test::octahedron());
  for (int si = 0; si <= 6; ++si) {
    const Scheme s = static_cast<Scheme>(si);
    algo::Subdivider d;
    d.rebuild(control, {s, 3, BoundaryInterpolation::EdgeOnly});
    double lo = 1e9, hi = -1e9;
    for (const auto& q : d.result().position) {
      const double l1 = std::abs(q.x) + std::abs(q.y) + std::abs(q.z);
      lo = std::min(lo, l1);
      hi = std::max(hi, l1);
    }
    if (s == Scheme::Triangle) {
      EXPECT_NEAR(lo, 1.0, 1e-12);
      EXPECT_NEAR(hi, 1.0, 1e-12);
    } else if (s == Scheme::Butterfly || s == Scheme::Zorin) {
      EXPECT_GT(hi, 1.0 + 1e-3) << algo::scheme_name(s);
    } else {
      EXPECT_LT(hi, 1.0 + 1e-12) << algo::scheme_name(s);  // convex hull property
      EXPECT_LT(lo, 1.0 - 1e-3) << algo::scheme_name(s);
    }
  }
}

}  // namespace
}  // namespace slv
