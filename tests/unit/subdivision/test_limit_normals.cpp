// Limit normals of Catmull-Clark and Loop against OpenSubdiv's Limit() tangents on the
// feature shapes: every vertex where the limit normal is one direction (interior
// smooth and dart vertices, boundary creases and corners) within 1e-6 of the oracle;
// interior creases and corners (two normals in the limit) get the averaged normal.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "nodes/subdivision/limit_normals.h"
#include "nodes/subdivision/subdivision.h"
#include "osd_oracle.h"
#include "shapes.h"
#include "util/parallel.h"

namespace slv {
namespace {

using nodes::BoundaryInterpolation;
using nodes::Scheme;
using nodes::Subdivider;
using Osd = test::OsdLimitNormals;

struct Tally {
  size_t compared = 0, two_sided = 0;
};

void expect_normals_match(const test::Shape& shape, Scheme scheme, test::OsdScheme osd, int level, Tally& tally,
                          BoundaryInterpolation bi = BoundaryInterpolation::EdgeOnly) {
  SCOPED_TRACE(shape.name + " level " + std::to_string(level));
  Subdivider s;
  s.rebuild(test::to_mesh(shape.soup), {scheme, level, bi});
  const qe::Mesh& r = s.result();
  ASSERT_EQ(r.normal.size(), r.vertex_count());
  EXPECT_EQ(s.stats().limit_normals + s.stats().averaged_normals, r.vertex_count());
  const Osd o = test::osd_limit_normals(shape.soup, osd,
                                        level, bi == BoundaryInterpolation::EdgeAndCorner ? test::OsdBoundary::EdgeAndCorner
                                                                                           : test::OsdBoundary::EdgeOnly);
  const double diag = test::bbox_diagonal(o.position);
  std::vector<uint32_t> match;
  std::string why;
  ASSERT_GE(test::max_matched_distance(r.position, o.position, 1e-3 * diag, &why, &match), 0.0) << why;
  size_t averaged_expected = 0;
  for (size_t i = 0; i < r.vertex_count(); ++i) {
    const uint32_t j = match[i];
    const glm::dvec3 n = r.normal[i];
    ASSERT_NEAR(glm::length(n), 1.0, 1e-12) << "vertex " << i;
    const bool one_sided = o.boundary[j] || o.rule[j] == Osd::Smooth || o.rule[j] == Osd::Dart;
    if (one_sided) {
      ASSERT_GT(glm::length(o.normal[j]), 0.5) << "oracle normal of vertex " << j;
      EXPECT_LE(glm::length(n - o.normal[j]), 1e-6)
          << "vertex " << i << " rule " << int(o.rule[j]) << " boundary " << int(o.boundary[j]) << ": ours (" << n.x
          << ", " << n.y << ", " << n.z << ") oracle (" << o.normal[j].x << ", " << o.normal[j].y << ", "
          << o.normal[j].z << ")";
      ++tally.compared;
    } else {
      // OpenSubdiv returns one side of the crease; the average lies between the sides.
      EXPECT_GT(glm::dot(n, o.normal[j]), 0.0) << "vertex " << i;
      ++tally.two_sided;
      ++averaged_expected;
    }
  }
  EXPECT_EQ(s.stats().averaged_normals, averaged_expected);
}

TEST(SubdivisionLimitNormals, CatmullClarkMatchesOpenSubdiv) {
  Tally t;
  for (const auto& shape : test::catmark_shapes())
    for (int level = 1; level <= 3; ++level) expect_normals_match(shape, Scheme::CatmullClark, test::OsdScheme::Catmark, level, t);
  EXPECT_GT(t.compared, 10000u);
  EXPECT_GT(t.two_sided, 100u);  // the creased cubes and corners reach that branch
}

TEST(SubdivisionLimitNormals, LoopMatchesOpenSubdiv) {
  Tally t;
  for (const auto& shape : test::loop_shapes())
    for (int level = 1; level <= 3; ++level) expect_normals_match(shape, Scheme::Loop, test::OsdScheme::Loop, level, t);
  EXPECT_GT(t.compared, 10000u);
  EXPECT_GT(t.two_sided, 50u);
}

TEST(SubdivisionLimitNormals, EdgeAndCornerBoundaryCorners) {
  Tally t;
  const test::Shape grid{"open_grid", test::open_grid(3)};
  const test::Shape tri{"open_tri_grid", test::triangulated(test::open_grid(3))};
  for (int level = 1; level <= 3; ++level) {
    expect_normals_match(grid, Scheme::CatmullClark, test::OsdScheme::Catmark, level, t, BoundaryInterpolation::EdgeAndCorner);
    expect_normals_match(tri, Scheme::Loop, test::OsdScheme::Loop, level, t, BoundaryInterpolation::EdgeAndCorner);
  }
  EXPECT_GT(t.compared, 500u);
}

// Independent of the oracle: a planar grid's normals are exactly +z (the orientation
// of the ccw facets), a closed convex cage's point outwards.
TEST(SubdivisionLimitNormals, OrientationFollowsTheFacets) {
  for (Scheme sc : {Scheme::CatmullClark, Scheme::Loop}) {
    auto soup = sc == Scheme::Loop ? test::triangulated(test::open_grid(4)) : test::open_grid(4);
    for (auto& p : soup.positions) p.z = 0.0;  // (the test grid has bumps)
    Subdivider s;
    s.rebuild(test::to_mesh(soup), {sc, 2, BoundaryInterpolation::EdgeOnly});
    for (const auto& n : s.result().normal) EXPECT_NEAR(glm::length(n - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
    const auto cube = sc == Scheme::Loop ? test::triangulated(test::cube()) : test::cube();
    Subdivider c;
    c.rebuild(test::to_mesh(cube), {sc, 3, BoundaryInterpolation::EdgeOnly});
    glm::dvec3 centre(0.0);
    for (const auto& p : c.result().position) centre += p;
    centre /= double(c.result().vertex_count());
    for (size_t v = 0; v < c.result().vertex_count(); ++v)
      EXPECT_GT(glm::dot(c.result().normal[v], c.result().position[v] - centre), 0.0) << v;
  }
}

// A position update recomputes the normals: equal to a fresh rebuild at the moved cage.
TEST(SubdivisionLimitNormals, FollowPositionUpdates) {
  qe::Mesh control = test::to_mesh(test::torus(8, 6));
  Subdivider s;
  s.rebuild(control, {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});
  const auto before = s.result().normal;
  for (auto& p : control.position) p.z += 0.3 * p.x * p.x;
  s.update_positions(control.position);
  Subdivider fresh;
  fresh.rebuild(control, {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});
  ASSERT_EQ(s.result().normal.size(), fresh.result().normal.size());
  double moved = 0.0;
  for (size_t v = 0; v < before.size(); ++v) {
    EXPECT_LE(glm::length(s.result().normal[v] - fresh.result().normal[v]), 1e-12);
    moved = std::max(moved, glm::length(s.result().normal[v] - before[v]));
  }
  EXPECT_GT(moved, 0.1);
  EXPECT_EQ(s.stats().topology_builds, 1u);
}

// Only Catmull-Clark and Loop at levels >= 1 have limit normals, and only when asked.
TEST(SubdivisionLimitNormals, OnlyWhereDefined) {
  const qe::Mesh tri = test::to_mesh(test::octahedron());
  for (Scheme sc : {Scheme::Triangle, Scheme::Butterfly, Scheme::Zorin, Scheme::DooSabin, Scheme::Sqrt3}) {
    Subdivider s;
    s.rebuild(tri, {sc, 2, BoundaryInterpolation::EdgeOnly});
    EXPECT_TRUE(s.result().normal.empty()) << nodes::scheme_name(sc);
  }
  Subdivider off;
  nodes::SubdivisionOptions o{Scheme::Loop, 2, BoundaryInterpolation::EdgeOnly};
  o.limit_normals = false;
  off.rebuild(tri, o);
  EXPECT_TRUE(off.result().normal.empty());
  Subdivider on;
  on.rebuild(tri, {Scheme::Loop, 2, BoundaryInterpolation::EdgeOnly});
  EXPECT_EQ(on.result().normal.size(), on.result().vertex_count());
  on.rebuild(tri, {Scheme::Loop, 0, BoundaryInterpolation::EdgeOnly});  // the control mesh itself
  EXPECT_TRUE(on.result().normal.empty());
}

// Beyond kLimitNormalMaxVertices the rebuild leaves the normals to the renderer.
TEST(SubdivisionLimitNormals, LargeMeshesLeaveNormalsToTheRenderer) {
  const qe::Mesh cage = test::to_mesh(test::torus(40, 40));  // 1600 quads
  Subdivider s;
  s.rebuild(cage, {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});  // 102400 vertices
  ASSERT_LE(s.result().vertex_count(), nodes::kLimitNormalMaxVertices);
  EXPECT_EQ(s.result().normal.size(), s.result().vertex_count());
  s.rebuild(cage, {Scheme::CatmullClark, 4, BoundaryInterpolation::EdgeOnly});  // 409600
  ASSERT_GT(s.result().vertex_count(), nodes::kLimitNormalMaxVertices);
  EXPECT_TRUE(s.result().normal.empty());
  EXPECT_EQ(s.stats().limit_normals, 0u);
}

// The two-thread split (above 50k vertices) gives the one-thread result.
TEST(SubdivisionLimitNormals, TwoThreadsSameNormals) {
  Subdivider s;
  s.rebuild(test::to_mesh(test::torus(64, 64)), {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});
  ASSERT_GT(s.result().vertex_count(), 100'000u);
  const bool saved = util::second_thread_allowed();
  std::vector<glm::dvec3> one, two;
  util::second_thread_allowed() = false;
  const auto c1 = nodes::subdiv::limit_normals(s.result(), true, one);
  util::second_thread_allowed() = true;
  const auto c2 = nodes::subdiv::limit_normals(s.result(), true, two);
  util::second_thread_allowed() = saved;
  EXPECT_EQ(one, two);
  EXPECT_EQ(c1.limit, c2.limit);
  EXPECT_EQ(c1.limit, s.result().vertex_count());  // a smooth closed torus: all limit normals
}

}  // namespace
}  // namespace slv
