// Convex hull properties: a closed consistent mesh (check_mesh, Euler 2), every facet
// a supporting plane of the input (exact orient3d of each facet against every point,
// evaluated by CGAL, not by our predicates), and the vertex set equal to CGAL's
// convex_hull_3 on general input. Degenerate inputs give the documented shapes.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "algorithms/hull/hull.h"
#include "quadedge/checks.h"

using slv::geom::Accuracy;
using slv::algo::convex_hull;
using slv::algo::HullResult;
using slv::algo::HullShape;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

std::vector<glm::dvec3> cube(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<glm::dvec3> p(n);
  for (auto& q : p) q = {u(rng), u(rng), u(rng)};
  return p;
}

std::vector<glm::dvec3> sphere(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<glm::dvec3> p(n);
  for (auto& q : p) {
    glm::dvec3 v{g(rng), g(rng), g(rng)};
    q = v / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  }
  return p;
}

int cgal_orient(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                const glm::dvec3& d) {
  auto s = CGAL::orientation(K::Point_3(a.x, a.y, a.z), K::Point_3(b.x, b.y, b.z),
                             K::Point_3(c.x, c.y, c.z), K::Point_3(d.x, d.y, d.z));
  return s == CGAL::POSITIVE ? 1 : (s == CGAL::NEGATIVE ? -1 : 0);
}

std::set<std::tuple<double, double, double>> cgal_hull_vertices(const std::vector<glm::dvec3>& p) {
  std::vector<K::Point_3> q;
  for (auto& v : p) q.emplace_back(v.x, v.y, v.z);
  CGAL::Polyhedron_3<K> poly;
  CGAL::convex_hull_3(q.begin(), q.end(), poly);
  std::set<std::tuple<double, double, double>> s;
  for (auto v = poly.vertices_begin(); v != poly.vertices_end(); ++v)
    s.insert({v->point().x(), v->point().y(), v->point().z()});
  return s;
}

// Closed, outward, convex, contains every input point.
void expect_valid_polyhedron(const std::vector<glm::dvec3>& pts, const slv::qe::Mesh& m) {
  const auto problems = slv::qe::check_mesh(m);
  ASSERT_TRUE(problems.empty()) << problems.front();
  EXPECT_EQ(slv::qe::euler_characteristic(m), 2);
  const size_t F = m.facet_count();
  EXPECT_EQ(m.face_count(), F) << "a closed hull has no holes";
  EXPECT_EQ(3 * F, 2 * m.edge_count()) << "all facets are triangles";
  size_t violations = 0;
  for (size_t f = 0; f < m.face_count(); ++f) {
    const slv::qe::QEdge e = m.face_edge(f);
    const glm::dvec3& a = m.position[m.org(e)];
    const glm::dvec3& b = m.position[m.org(m.lnext(e))];
    const glm::dvec3& c = m.position[m.org(m.lnext(m.lnext(e)))];
    for (const auto& p : pts) violations += cgal_orient(a, b, c, p) > 0;
  }
  EXPECT_EQ(violations, 0u) << "points outside a facet plane";
}

// The hull of the k x k x k grid of spacing 0.1 is the box: 8 vertices, 12 triangles,
// whatever the points on its faces and edges (coplanar neighbours everywhere).
// `seeded`: whether k^3 >= kSeedMin takes the seeded start.
void expect_grid_hull_is_box(int k, bool seeded) {
  std::vector<glm::dvec3> pts;
  for (int x = 0; x < k; ++x)
    for (int y = 0; y < k; ++y)
      for (int z = 0; z < k; ++z) pts.push_back({x * 0.1, y * 0.1, z * 0.1});
  slv::qe::Mesh m;
  const HullResult r = convex_hull(pts, Accuracy::Float, m);
  EXPECT_EQ(r.stats.seeded, seeded);
  expect_valid_polyhedron(pts, m);
  EXPECT_EQ(m.vertex_count(), 8u);
  EXPECT_EQ(m.facet_count(), 12u);
}

}  // namespace

class ConvexHullGeneral : public ::testing::TestWithParam<Accuracy> {};

TEST_P(ConvexHullGeneral, RandomCubeMatchesCgal) {
  const auto pts = cube(3000, 7);
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, GetParam(), m);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.shape, HullShape::Polyhedron);
  EXPECT_TRUE(r.warnings.empty());
  expect_valid_polyhedron(pts, m);
  std::set<std::tuple<double, double, double>> ours;
  for (auto& p : m.position) ours.insert({p.x, p.y, p.z});
  EXPECT_EQ(ours, cgal_hull_vertices(pts));
  for (size_t i = 0; i < m.vertex_count(); ++i)
    EXPECT_EQ(m.position[i], pts[r.vertex_input[i]]);
}

TEST_P(ConvexHullGeneral, SphereEveryPointIsAVertex) {
  const auto pts = sphere(2000, 3);
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, GetParam(), m);
  ASSERT_TRUE(r.ok);
  expect_valid_polyhedron(pts, m);
  EXPECT_EQ(m.position.size(), cgal_hull_vertices(pts).size());
  EXPECT_EQ(m.facet_count(), 2 * m.vertex_count() - 4);
}

INSTANTIATE_TEST_SUITE_P(Accuracies, ConvexHullGeneral,
                         ::testing::Values(Accuracy::Float, Accuracy::Exact,
                                           Accuracy::FloatNaive));

TEST(ConvexHull, DuplicatesAreMerged) {
  auto pts = cube(500, 11);
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i) { pts.push_back(pts[i]); pts.push_back(pts[i]); }
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, Accuracy::Float, m);
  expect_valid_polyhedron(pts, m);
  EXPECT_EQ(m.position.size(), cgal_hull_vertices(pts).size());
}

TEST(ConvexHull, CubeWithPointsOnFacesAndEdgesHasEightVertices) {
  // A 5x5x5 integer grid: 98 points on the boundary, only 8 are vertices; every facet
  // of the answer is coplanar with its neighbours (maximally degenerate for orient3d).
  // 125 points: below kSeedMin, so the unseeded Quickhull.
  expect_grid_hull_is_box(5, false);
}

TEST(ConvexHull, CoplanarIsATwoSidedPolygon) {
  // Exactly coplanar (z = x + 2y on small integers), tilted, with interior points.
  std::vector<glm::dvec3> pts;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      if (x * x + y * y <= 10) pts.push_back({double(x), double(y), double(x + 2 * y)});
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, Accuracy::Float, m);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.shape, HullShape::Polygon);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(slv::qe::check_mesh(m).empty());
  // The integer points of the disc x^2 + y^2 <= 10: the hull corners are
  // (+-3,+-1) and (+-1,+-3); (+-3,0) and (0,+-3) lie on hull edges and are dropped.
  EXPECT_EQ(m.facet_count(), 2u);
  EXPECT_EQ(m.edge_count(), m.vertex_count());
  EXPECT_EQ(slv::qe::euler_characteristic(m), 2);
  EXPECT_EQ(m.vertex_count(), 8u);  // (+-3,+-1), (+-1,+-3)
}

TEST(ConvexHull, CollinearIsASegment) {
  std::vector<glm::dvec3> pts;
  for (int i = 0; i < 20; ++i) pts.push_back({1 + 0.5 * i, 2 - 0.25 * i, 3 + i * 2.0});
  std::swap(pts[3], pts[19]);
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, Accuracy::Float, m);
  EXPECT_EQ(r.shape, HullShape::Segment);
  EXPECT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(m.vertex_count(), 2u);
  EXPECT_EQ(m.edge_count(), 1u);
  EXPECT_EQ(m.facet_count(), 0u);
  std::set<uint32_t> ends(r.vertex_input.begin(), r.vertex_input.end());
  EXPECT_EQ(ends, (std::set<uint32_t>{0, 3}));  // the extremes (index 19 moved to 3)
}

TEST(ConvexHull, TinyInputs) {
  slv::qe::Mesh m;
  auto r0 = convex_hull({}, Accuracy::Float, m);
  EXPECT_EQ(r0.shape, HullShape::Empty);
  EXPECT_EQ(m.vertex_count(), 0u);
  auto r1 = convex_hull({{1, 2, 3}, {1, 2, 3}}, Accuracy::Float, m);
  EXPECT_EQ(r1.shape, HullShape::Point);
  EXPECT_EQ(m.vertex_count(), 1u);
  auto r2 = convex_hull({{0, 0, 0}, {1, 0, 0}}, Accuracy::Float, m);
  EXPECT_EQ(r2.shape, HullShape::Segment);
  auto r3 = convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, Accuracy::Float, m);
  EXPECT_EQ(r3.shape, HullShape::Polygon);
  EXPECT_EQ(m.facet_count(), 2u);
  const std::vector<glm::dvec3> tet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  auto r4 = convex_hull(tet, Accuracy::Float, m);
  EXPECT_EQ(r4.shape, HullShape::Polyhedron);
  expect_valid_polyhedron(tet, m);
  EXPECT_EQ(m.facet_count(), 4u);
}

TEST(ConvexHull, NonFiniteIsAnError) {
  slv::qe::Mesh m;
  auto r = convex_hull({{0, 0, 0}, {NAN, 0, 0}, {0, 1, 0}, {0, 0, 1}}, Accuracy::Float, m);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.errors.empty());
  EXPECT_EQ(m.vertex_count(), 0u);
}

TEST(ConvexHull, NaiveOnNearlyCoplanarTerminates) {
  // Points within a few ulps of a plane: naive orient3d contradicts itself; the
  // algorithm must finish and give a consistent (if imperfect) closed mesh.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<glm::dvec3> pts{{0, 0, -1}, {10, 0, 0}, {0, 10, 0}, {-10, -10, 0}};
  for (int i = 0; i < 2000; ++i) {
    const double x = u(rng) * 4 - 2, y = u(rng) * 4 - 2;
    pts.push_back({x, y, 1e-17 * (u(rng) - 0.5)});
  }
  slv::qe::Mesh m;
  auto r = convex_hull(pts, Accuracy::FloatNaive, m);
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(slv::qe::check_mesh(m).empty());
  auto rf = convex_hull(pts, Accuracy::Float, m);
  expect_valid_polyhedron(pts, m);
}

TEST(ConvexHull, RandomDegenerateMixes) {
  // Small random sets on a 4x4x4 integer grid: duplicates, coplanar and collinear
  // subsets everywhere. Each result is a consistent mesh of the documented shape; the
  // polyhedra are convex, contain every point and have CGAL's vertex set.
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> c(0, 3), n(1, 30);
  size_t removed = 0;
  for (int trial = 0; trial < 150; ++trial) {
    std::vector<glm::dvec3> p(n(rng));
    for (auto& q : p) q = {double(c(rng)), double(c(rng)), double(c(rng))};
    slv::qe::Mesh m;
    HullResult r = convex_hull(p, Accuracy::Float, m);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(slv::qe::check_mesh(m).empty());
    if (r.shape == HullShape::Polyhedron) {
      expect_valid_polyhedron(p, m);
      // Exactly the extreme points: points that were extreme when added but ended up
      // inside a flat region or a straight hull edge were removed (flat_vertices.h).
      std::set<std::tuple<double, double, double>> ours;
      for (auto& v : m.position) ours.insert({v.x, v.y, v.z});
      const auto ref = cgal_hull_vertices(p);
      EXPECT_EQ(ours, ref);
      removed += r.stats.flat_vertices_removed;
    } else {
      EXPECT_FALSE(r.warnings.empty());
      if (r.shape == HullShape::Polygon) {
        EXPECT_EQ(m.facet_count(), 2u);
      }
    }
  }
  EXPECT_GT(removed, 0u);  // the pass had work to do on these inputs
}

// The hull of p is a valid convex polyhedron whose vertices are exactly CGAL's.
HullResult expect_exact_hull(const std::vector<glm::dvec3>& p, const slv::algo::HullOptions& o) {
  slv::qe::Mesh m;
  HullResult r = convex_hull(p, Accuracy::Float, m, o);
  EXPECT_EQ(r.shape, HullShape::Polyhedron);
  EXPECT_TRUE(slv::qe::check_mesh(m).empty());
  expect_valid_polyhedron(p, m);
  std::set<std::tuple<double, double, double>> ours;
  for (auto& v : m.position) ours.insert({v.x, v.y, v.z});
  EXPECT_EQ(ours, cgal_hull_vertices(p));
  return r;
}

// Larger degenerate clouds (integer grids, seeded start included): still exactly the
// extreme points, and a valid convex polyhedron.
TEST(ConvexHull, GridCloudsHaveExactlyTheExtremePoints) {
  std::mt19937 rng(7);
  size_t removed = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int side = 3 + trial % 6;
    std::uniform_int_distribution<int> c(0, side);
    std::vector<glm::dvec3> p(trial < 6 ? 200 : 6000);
    for (auto& q : p) q = {double(c(rng)), double(c(rng)), double(c(rng))};
    if (trial % 3 == 0)  // a flattened cloud: many coplanar hull points
      for (auto& q : p) q.z = std::min(q.z, 1.0);
    SCOPED_TRACE("trial " + std::to_string(trial));
    removed += expect_exact_hull(p, {}).stats.flat_vertices_removed;
  }
  EXPECT_GT(removed, 0u);  // the flat-vertex pass had work to do on these clouds
}

// Points exactly on the faces and edges of a box (dyadic coordinates, so every one is
// exactly on its plane) plus its corners: the hull is the box, 8 vertices, whatever
// the insertion order made of the points on the faces and edges first.
TEST(ConvexHull, PointsOnBoxFacesAndEdgesLeaveTheCorners) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> d(1, 63);
  size_t removed = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<glm::dvec3> p;
    for (int i = 0; i < 3000; ++i) {
      glm::dvec3 q{d(rng) / 64.0, d(rng) / 64.0, d(rng) / 64.0};
      const int axis = i % 3;
      q[axis] = (i / 3) % 2;          // on a face
      if (i % 7 == 0) q[(axis + 1) % 3] = (i / 7) % 2;  // on an edge
      p.push_back(q);
    }
    for (int c = 0; c < 8; ++c) p.push_back({double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)});
    std::shuffle(p.begin(), p.end(), rng);
    slv::qe::Mesh m;
    slv::algo::HullOptions o;
    o.seed = 77 + trial;
    HullResult r = convex_hull(p, Accuracy::Float, m, o);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_EQ(r.shape, HullShape::Polyhedron);
    EXPECT_TRUE(slv::qe::check_mesh(m).empty());
    expect_valid_polyhedron(p, m);
    EXPECT_EQ(m.vertex_count(), 8u);
    EXPECT_EQ(m.facet_count(), 12u);
    removed += r.stats.flat_vertices_removed;
  }
  EXPECT_GT(removed, 0u);  // points on faces and edges were hull vertices before the pass
}

// The documented case: an integer disc in the plane z = 0 plus an apex. Points on the
// straight rim segments and inside the disc are not extreme.
TEST(ConvexHull, DiscAndApexKeepsOnlyCorners) {
  std::vector<glm::dvec3> p;
  for (int x = -6; x <= 6; ++x)
    for (int y = -6; y <= 6; ++y)
      if (x * x + y * y <= 36) p.push_back({double(x), double(y), 0.0});
  p.push_back({0.5, 0.25, 5.0});
  for (int order = 0; order < 4; ++order) {  // whatever the insertion order
    slv::algo::HullOptions o;
    o.seed = 1000 + order;
    expect_exact_hull(p, o);
  }
}

// Inputs of at least quickhull::kSeedMin points take the seeded start (the hull of the
// extreme points in 26 directions, the points inside it dropped in one pass): the same
// properties must hold there, and degenerate large inputs must still fall back.
class ConvexHullSeeded : public ::testing::TestWithParam<Accuracy> {};

TEST_P(ConvexHullSeeded, LargeCubeAndBallMatchCgal) {
  for (int shape = 0; shape < 2; ++shape) {
    auto pts = cube(20000, 19 + shape);
    if (shape == 1) {  // a ball: keep the points of the cube inside the unit sphere
      std::vector<glm::dvec3> ball;
      for (auto& p : pts)
        if (p.x * p.x + p.y * p.y + p.z * p.z <= 1) ball.push_back(p);
      pts = ball;
    }
    ASSERT_GE(pts.size(), 4096u);
    slv::qe::Mesh m;
    HullResult r = convex_hull(pts, GetParam(), m);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.shape, HullShape::Polyhedron);
    EXPECT_TRUE(r.stats.seeded) << "the seeded start was not taken";
    expect_valid_polyhedron(pts, m);
    std::set<std::tuple<double, double, double>> ours;
    for (auto& p : m.position) ours.insert({p.x, p.y, p.z});
    EXPECT_EQ(ours, cgal_hull_vertices(pts)) << "shape " << shape;
  }
}

TEST_P(ConvexHullSeeded, LargeSphereKeepsEveryPoint) {
  const auto pts = sphere(6000, 5);
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, GetParam(), m);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.stats.seeded);
  expect_valid_polyhedron(pts, m);
  EXPECT_EQ(m.vertex_count(), cgal_hull_vertices(pts).size());
  EXPECT_EQ(m.facet_count(), 2 * m.vertex_count() - 4);
}

INSTANTIATE_TEST_SUITE_P(Accuracies, ConvexHullSeeded,
                         ::testing::Values(Accuracy::Float, Accuracy::Exact,
                                           Accuracy::FloatNaive));

TEST(ConvexHullSeeded, LargeGridWithPointsOnFacesAndEdges) {
  // 20^3 grid points (at least kSeedMin: seeded): the 26 extreme directions meet ties
  // everywhere (whole faces and edges of the box are extreme), 2168 boundary points,
  // 8 vertices.
  expect_grid_hull_is_box(20, true);
}

TEST(ConvexHullSeeded, LargeDuplicatesOfFewPoints) {
  // 5000 copies of the 8 corners of a box and of its centre: only the corners remain.
  std::vector<glm::dvec3> pts;
  for (int k = 0; k < 5000; ++k)
    for (int c = 0; c < 9; ++c)
      pts.push_back(c == 8 ? glm::dvec3{0.5, 0.5, 0.5}
                           : glm::dvec3{double(c & 1), double((c >> 1) & 1), double(c >> 2)});
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, Accuracy::Float, m);
  expect_valid_polyhedron(pts, m);
  EXPECT_EQ(m.vertex_count(), 8u);
}

TEST(ConvexHullSeeded, LargeCoplanarFallsBackToPolygon) {
  std::vector<glm::dvec3> pts;
  for (int x = -40; x <= 40; ++x)
    for (int y = -40; y <= 40; ++y)
      if (x * x + y * y <= 1600) pts.push_back({double(x), double(y), double(3 * x - y)});
  ASSERT_GE(pts.size(), 4096u);
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, Accuracy::Float, m);
  EXPECT_FALSE(r.stats.seeded) << "a flat seed must fall back";
  EXPECT_EQ(r.shape, HullShape::Polygon);
  EXPECT_TRUE(slv::qe::check_mesh(m).empty());
  EXPECT_EQ(m.facet_count(), 2u);
}

TEST(ConvexHullSeeded, ExtremesCoplanarButInputNot) {
  // Random integer points of a disc, exactly on the plane z = 2x + 3y (which no
  // extreme direction is normal to), with one point just off the plane in the middle:
  // every one of the 26 extreme directions picks a point of the rim, so the seed hull
  // is flat and the tetrahedron start must take over (a missed apex would be wrong).
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> u(-1000000, 1000000);
  std::vector<glm::dvec3> pts;
  while (pts.size() < 6000) {
    const double x = u(rng), y = u(rng);
    if (x * x + y * y <= 1e12) pts.push_back({x, y, 2 * x + 3 * y});
  }
  pts.push_back({0.5, 0.25, 1.75 + 1e-6});
  slv::qe::Mesh m;
  HullResult r = convex_hull(pts, Accuracy::Float, m);
  EXPECT_FALSE(r.stats.seeded) << "a flat seed must fall back";
  EXPECT_EQ(r.shape, HullShape::Polyhedron);
  expect_valid_polyhedron(pts, m);
  EXPECT_EQ(m.position.size(), cgal_hull_vertices(pts).size());
  EXPECT_EQ(r.vertex_input.back(), pts.size() - 1) << "the apex is a vertex";
}
