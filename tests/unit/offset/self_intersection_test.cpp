// The self-intersection count: the exact triangle tests, the grid broad phase against
// an all-pairs oracle, and the offsets that do and do not fold through themselves.
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "algorithms/offset/offset.h"
#include "algorithms/offset/self_intersections.h"
#include "test_meshes.h"

namespace slv::test {
namespace {

using algo::OffsetType;
using algo::Offsetter;
using algo::offset_detail::triangles_intersect;

bool tri(std::initializer_list<glm::dvec3> a, std::initializer_list<uint32_t> ia,
         std::initializer_list<glm::dvec3> b, std::initializer_list<uint32_t> ib) {
  return triangles_intersect(a.begin(), ia.begin(), b.begin(), ib.begin());
}

TEST(TriangleIntersection, DisjointCrossingAndTouching) {
  // Crossing: a vertical triangle through a horizontal one.
  EXPECT_TRUE(tri({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}, {0, 1, 2},
                  {{0.5, 0.5, -1}, {0.5, 0.5, 1}, {1.5, 0.5, 0}}, {3, 4, 5}));
  // Disjoint: the same, lifted.
  EXPECT_FALSE(tri({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}, {0, 1, 2},
                   {{0.5, 0.5, 1}, {0.5, 0.5, 2}, {1.5, 0.5, 1.5}}, {3, 4, 5}));
  // Touching at a point with distinct ids counts (the mesh is not welded there).
  EXPECT_TRUE(tri({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2},
                  {{0, 0, 0}, {-1, 0, 1}, {0, -1, 1}}, {3, 4, 5}));
}

TEST(TriangleIntersection, SharedVertexAndEdge) {
  // Sharing vertex 0 and nothing else: no intersection.
  EXPECT_FALSE(tri({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2},
                   {{0, 0, 0}, {-1, 0, 1}, {0, -1, 1}}, {0, 4, 5}));
  // Sharing vertex 0, and the second pierces the first.
  EXPECT_TRUE(tri({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2},
                  {{0, 0, 0}, {0.5, 0.2, -1}, {0.2, 0.5, 1}}, {0, 4, 5}));
  // Sharing an edge, a proper dihedral angle: no intersection.
  EXPECT_FALSE(tri({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2},
                   {{0, 0, 0}, {1, 0, 0}, {0.5, -1, 0.3}}, {0, 1, 6}));
  // Coplanar on opposite sides of the shared edge: a flat pair, no intersection.
  EXPECT_FALSE(tri({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2},
                   {{1, 0, 0}, {0, 0, 0}, {0.5, -1, 0}}, {1, 0, 6}));
  // Coplanar on the same side: folded flat onto each other.
  EXPECT_TRUE(tri({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2},
                  {{1, 0, 0}, {0, 0, 0}, {0.5, 0.5, 0}}, {1, 0, 6}));
}

// Random triangles in a box as one mesh of separate facets: the grid count equals the
// all-pairs count.
TEST(SelfIntersections, GridAgreesWithAllPairs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 4), d(-0.4, 0.4);
  qe::PolygonSoup s;
  for (uint32_t i = 0; i < 300; ++i) {
    const glm::dvec3 c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) s.positions.push_back(c + glm::dvec3(d(rng), d(rng), d(rng)));
    s.add_facet({3 * i, 3 * i + 1, 3 * i + 2});
  }
  qe::Mesh m;
  qe::build_mesh(s, m);
  ASSERT_EQ(m.facet_count(), 300u);
  size_t brute = 0;
  std::vector<std::array<uint32_t, 3>> f;
  qe::for_each_facet(m, [&](qe::Index fa) {
    std::array<uint32_t, 3> t{};
    int k = 0;
    for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(fa))) t[k++] = m.org(e);
    f.push_back(t);
  });
  for (size_t i = 0; i < f.size(); ++i)
    for (size_t j = i + 1; j < f.size(); ++j) {
      const glm::dvec3 a[3] = {m.position[f[i][0]], m.position[f[i][1]], m.position[f[i][2]]};
      const glm::dvec3 b[3] = {m.position[f[j][0]], m.position[f[j][1]], m.position[f[j][2]]};
      brute += triangles_intersect(a, f[i].data(), b, f[j].data());
    }
  EXPECT_GT(brute, 10u);  // the test means something
  EXPECT_EQ(algo::count_intersecting_facet_pairs(m), brute);
}

TEST(SelfIntersections, ThinOffsetsAreClean) {
  for (OffsetType type : {OffsetType::Angular, OffsetType::Rounded, OffsetType::Perforated}) {
    Offsetter o;
    o.rebuild(grid_mesh(4, 3), type, 0.2, 0.1);  // below the size limit: counted
    EXPECT_EQ(o.stats().self_intersections, 0u);
    o.rebuild(octahedron_mesh(), type, 0.2, 0.1);
    EXPECT_EQ(o.stats().self_intersections, 0u);
  }
}

// A non-finite coordinate (which the Offsetter refuses, but the count may be called on
// any mesh) neither hangs nor crashes: its facets are left out.
TEST(SelfIntersections, NonFinitePositionsAreSkipped) {
  qe::Mesh m = grid_mesh(3, 3);
  m.position[5].x = std::numeric_limits<double>::infinity();
  m.position[6].z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(algo::count_intersecting_facet_pairs(m), 0u);
}

// A parabolic trough z = x^2 (curvature radius 0.5 at its bottom) offset by h/2 = 1:
// the top sheet's normals cross before reaching it, so it folds through itself.
qe::Mesh trough() {
  qe::Mesh m = grid_mesh(8, 2);
  for (glm::dvec3& p : m.position) {
    p.x = (p.x - 4) * 0.25;
    p.z = p.x * p.x;
  }
  return m;
}

TEST(SelfIntersections, ThickOffsetFoldsAndIsCounted) {
  Offsetter o;
  o.rebuild(trough(), OffsetType::Angular, 0.2, 0);
  EXPECT_EQ(o.stats().self_intersections, 0u);
  o.update(trough(), 2.0, 0);
  ASSERT_NE(o.stats().self_intersections, size_t(-1));
  EXPECT_GT(o.stats().self_intersections, 0u);
  const size_t folded = o.stats().self_intersections;
  // Over the limit: not computed, reported as -1, until asked.
  o.set_auto_check_limit(4);
  o.update(trough(), 2.0, 0);
  EXPECT_EQ(o.stats().self_intersections, size_t(-1));
  EXPECT_EQ(o.count_self_intersections(4), size_t(-1));
  EXPECT_EQ(o.count_self_intersections(SIZE_MAX), folded);
  EXPECT_EQ(o.stats().self_intersections, folded);
}

}  // namespace
}  // namespace slv::test
