// Positions of the offsets, position-only updates, and bad or degenerate input.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "algorithms/offset/offset.h"
#include "util/parallel.h"
#include "test_meshes.h"

namespace slv::test {
namespace {

using algo::OffsetType;
using algo::Offsetter;

// Distance from the segment ab's line, measured in the z = 0 plane.
double line_distance_2d(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec2 d = glm::normalize(glm::dvec2(b - a));
  const glm::dvec2 q = glm::dvec2(p - a);
  return std::abs(q.x * d.y - q.y * d.x);
}

// A planar input: every vertex of the slab's top and bottom (and every frame vertex)
// lies at distance h/2 from the input plane; the angular rim apexes lie in it.
TEST(OffsetGeometry, PlanarInputOuterVerticesAtHalfHeight) {
  const double h = 0.3;
  const qe::Mesh g = grid_mesh(3, 2);
  for (OffsetType type : {OffsetType::Angular, OffsetType::Rounded, OffsetType::Perforated}) {
    Offsetter o;
    o.rebuild(g, type, h, 0.1);
    const qe::Mesh& r = o.result();
    size_t top = 0, bottom = 0, middle = 0;
    for (const glm::dvec3& p : r.position) {
      if (std::abs(p.z - h / 2) < 1e-12) ++top;
      else if (std::abs(p.z + h / 2) < 1e-12) ++bottom;
      else ++middle;
    }
    const size_t corners = 24, boundary = 10;
    if (type == OffsetType::Angular) {
      EXPECT_EQ(top, 12u);
      EXPECT_EQ(bottom, 12u);
      EXPECT_EQ(middle, boundary);  // the rim apexes, at z = 0
      for (size_t i = 24; i < r.vertex_count(); ++i) EXPECT_NEAR(r.position[i].z, 0, 1e-15);
    } else if (type == OffsetType::Perforated) {
      EXPECT_EQ(top, 12u + corners);
      EXPECT_EQ(bottom, 12u + corners);
      EXPECT_EQ(middle, 0u);
    } else {
      EXPECT_EQ(top, 12u);
      EXPECT_EQ(bottom, 12u);
      EXPECT_EQ(middle, boundary * (algo::kRoundedSegments - 1));
    }
  }
}

// The angular rim apex of the unit quad is pushed out by exactly `width` from both
// boundary edges at each corner (the mitre): the corner (0,0) goes to (-w,-w).
TEST(OffsetGeometry, AngularRimPushedOutByWidth) {
  const double w = 0.25;
  Offsetter o;
  o.rebuild(quad_mesh(), OffsetType::Angular, 0.2, w);
  const qe::Mesh& r = o.result();
  const glm::dvec3 corners[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  size_t apexes = 0;
  for (const glm::dvec3& p : r.position) {
    if (p.z != 0) continue;
    ++apexes;
    // Outside the square by w along both axes.
    EXPECT_NEAR(std::abs(p.x - 0.5), 0.5 + w, 1e-12);
    EXPECT_NEAR(std::abs(p.y - 0.5), 0.5 + w, 1e-12);
    double nearest = 1e9;
    for (int i = 0; i < 4; ++i)
      nearest = std::min(nearest, line_distance_2d(p, corners[i], corners[(i + 1) % 4]));
    EXPECT_NEAR(nearest, w, 1e-12);
  }
  EXPECT_EQ(apexes, 4u);
}

// The rounded rim is a half circle of radius h/2 about the boundary: on a straight
// boundary vertex (mid-edge of the grid) every rim vertex is at distance h/2 from it.
TEST(OffsetGeometry, RoundedRimIsHalfCircle) {
  const double h = 0.4;
  Offsetter o;
  o.rebuild(grid_mesh(2, 1), OffsetType::Rounded, h, 0.7);  // width does not apply
  const glm::dvec3 mid(1, 0, 0);  // a boundary vertex with a straight boundary
  size_t on_circle = 0;
  for (const glm::dvec3& p : o.result().position) {
    if (std::abs(p.x - 1) > 1e-12 || p.y > 1e-12) continue;  // the plane x = 1, y <= 0
    EXPECT_NEAR(glm::length(p - mid), h / 2, 1e-12);
    ++on_circle;
  }
  EXPECT_EQ(on_circle, size_t(algo::kRoundedSegments + 1));  // top, 7 rim, bottom
}

// The perforated hole of a square facet is inset by w from every edge (mitred): the
// inner corners of the unit quad are (w, w), (1-w, w), ...
TEST(OffsetGeometry, PerforatedHoleInsetByWidth) {
  const double w = 0.2, h = 0.1;
  Offsetter o;
  o.rebuild(quad_mesh(), OffsetType::Perforated, h, w);
  size_t inner = 0;
  for (const glm::dvec3& p : o.result().position) {
    const bool is_inner = p.x > 1e-9 && p.x < 1 - 1e-9;
    if (!is_inner) continue;
    ++inner;
    EXPECT_NEAR(std::abs(p.x - 0.5), 0.5 - w, 1e-12);
    EXPECT_NEAR(std::abs(p.y - 0.5), 0.5 - w, 1e-12);
    EXPECT_NEAR(std::abs(p.z), h / 2, 1e-12);
  }
  EXPECT_EQ(inner, 8u);
}

// A facet too small for its hole stays solid; the topology follows the width.
TEST(OffsetGeometry, PerforatedFacetTooSmallStaysSolid) {
  // The octahedron's facets have inradius sqrt(2) / (2 sqrt(3)) ~ 0.408.
  Offsetter o;
  o.rebuild(octahedron_mesh(), OffsetType::Perforated, 0.1, 0.5);
  EXPECT_EQ(o.result().facet_count(), 16u);  // every facet solid: two shells
  EXPECT_EQ(qe::topology(o.result()).components.size(), 2u);
  o.update(octahedron_mesh(), 0.1, 0.4);     // just below the inradius: all holed
  EXPECT_EQ(o.result().facet_count(), 72u);
  EXPECT_EQ(o.stats().topology_builds, 2u);  // the hole pattern changed: a rebuild
  o.update(octahedron_mesh(), 0.1, 0.3);     // same pattern: positions only
  EXPECT_EQ(o.stats().topology_builds, 2u);
  EXPECT_EQ(o.stats().geometry_updates, 1u);
  // Width 0 (the default): no holes at all.
  o.rebuild(quad_mesh(), OffsetType::Perforated, 0.1, 0.0);
  EXPECT_EQ(o.result().facet_count(), 2u + 4u);  // two copies and the boundary wall
  // A mixed mesh: the big quad holed, the thin sliver next to it solid.
  qe::PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0.5, 0}, {1.05, 0.5, 0}};
  s.add_facet({0, 1, 4, 2, 3});
  s.add_facet({1, 5, 4});
  Offsetter m;
  m.rebuild(build(s), OffsetType::Perforated, 0.1, 0.1);
  // 5 corners holed -> 15 facets; the sliver solid -> 2; 6 boundary edges -> 6 walls.
  EXPECT_EQ(m.result().facet_count(), 15u + 2u + 6u);
  EXPECT_EQ(qe::topology(m.result()).boundary_edges, 0u);
}

// A non-convex (L-shaped) facet: holed while the inset fits its arms (width 1), solid
// once the inset would turn its arms inside out.
TEST(OffsetGeometry, PerforatedNonConvexFacet) {
  qe::PolygonSoup s;
  s.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  s.add_facet({0, 1, 2, 3, 4, 5});
  const qe::Mesh l = build(s);
  Offsetter o;
  o.rebuild(l, OffsetType::Perforated, 0.1, 0.2);
  EXPECT_EQ(o.result().facet_count(), 3u * 6 + 6);  // frame + boundary wall
  // The reflex corner (1,1) goes to where the offset lines y = 0.8 and x = 0.8 meet.
  bool found = false;
  for (const glm::dvec3& p : o.result().position)
    if (std::abs(p.x - 0.8) < 1e-12 && std::abs(p.y - 0.8) < 1e-12) found = true;
  EXPECT_TRUE(found);
  o.update(l, 0.1, 0.6);
  EXPECT_EQ(o.result().facet_count(), 2u + 6);  // too small: solid
  EXPECT_EQ(o.stats().topology_builds, 2u);
}

// A position-only update gives the same mesh as a rebuild with the new values, and
// does not rebuild the topology.
TEST(OffsetUpdate, EqualsRebuild) {
  for (OffsetType type : {OffsetType::Angular, OffsetType::Rounded, OffsetType::Perforated}) {
    SCOPED_TRACE(static_cast<int>(type));
    qe::Mesh in = grid_mesh(4, 3);
    Offsetter live;
    live.rebuild(in, type, 0.2, 0.1);
    live.update(in, 0.35, 0.15);  // the height and width sliders
    for (size_t i = 0; i < in.position.size(); ++i)  // and a bend of the input
      in.position[i].z = 0.1 * in.position[i].x * in.position[i].x;
    live.update(in, 0.3, 0.12);
    EXPECT_EQ(live.stats().topology_builds, 1u);
    EXPECT_EQ(live.stats().geometry_updates, 2u);
    Offsetter fresh;
    fresh.rebuild(in, type, 0.3, 0.12);
    ASSERT_EQ(live.result().vertex_count(), fresh.result().vertex_count());
    ASSERT_EQ(live.result().edge_count(), fresh.result().edge_count());
    for (size_t i = 0; i < fresh.result().vertex_count(); ++i)
      EXPECT_EQ(live.result().position[i], fresh.result().position[i]) << i;
  }
}

TEST(OffsetUpdate, TypeOrTopologyChangeRebuilds) {
  Offsetter o;
  o.rebuild(quad_mesh(), OffsetType::Angular, 0.2, 0.1);
  o.rebuild(quad_mesh(), OffsetType::Rounded, 0.2, 0.1);
  EXPECT_EQ(o.stats().topology_builds, 2u);
  o.update(grid_mesh(2, 2), 0.2, 0.1);  // a different input: update notices and rebuilds
  EXPECT_EQ(o.stats().topology_builds, 3u);
  EXPECT_EQ(o.stats().geometry_updates, 0u);
  EXPECT_EQ(o.result().facet_count(), 2 * 4 + 8u * algo::kRoundedSegments);
}

// Surface ids of the input facets carry to every facet made from them.
TEST(OffsetInput, FacetSurfacesCarryOver) {
  qe::Mesh in = grid_mesh(2, 1);
  size_t facets = 0;
  qe::for_each_facet(in, [&](qe::Index f) { in.face_surface[f] = int32_t(10 + facets++); });
  ASSERT_EQ(facets, 2u);
  for (OffsetType type : {OffsetType::Angular, OffsetType::Rounded, OffsetType::Perforated}) {
    Offsetter o;
    o.rebuild(in, type, 0.1, 0.1);
    std::vector<size_t> per_surface(2, 0);
    qe::for_each_facet(o.result(), [&](qe::Index f) {
      const int32_t s = o.result().face_surface[f];
      ASSERT_TRUE(s == 10 || s == 11) << s;
      ++per_surface[s - 10];
    });
    EXPECT_EQ(per_surface[0], per_surface[1]);  // the grid is symmetric
  }
}

TEST(OffsetInput, BadValuesAreClearErrors) {
  Offsetter o;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(o.rebuild(quad_mesh(), OffsetType::Angular, nan, 0.1), std::invalid_argument);
  EXPECT_THROW(o.rebuild(quad_mesh(), OffsetType::Angular, 0.1, inf), std::invalid_argument);
  EXPECT_THROW(o.rebuild(quad_mesh(), static_cast<OffsetType>(7), 0.1, 0.1),
               std::invalid_argument);
  // A non-finite input position: an error naming the vertex, and the last result stays.
  Offsetter kept;
  kept.rebuild(quad_mesh(), OffsetType::Angular, 0.2, 0.1);
  qe::Mesh bad = quad_mesh();
  bad.position[2].y = nan;
  try {
    kept.update(bad, 0.3, 0.1);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(kept.rebuild(bad, OffsetType::Perforated, 0.3, 0.1), std::invalid_argument);
  EXPECT_EQ(kept.result().facet_count(), 10u);
  kept.update(quad_mesh(), 0.3, 0.1);
  EXPECT_EQ(kept.stats().geometry_updates, 1u);
  // Negative height: its magnitude; negative width: 0.
  Offsetter a, b;
  a.rebuild(cube_mesh(), OffsetType::Angular, -0.2, -1);
  b.rebuild(cube_mesh(), OffsetType::Angular, 0.2, 0);
  EXPECT_EQ(a.result().position, b.result().position);
}

TEST(OffsetInput, SlfTypeValues) {
  OffsetType t = OffsetType::Rounded;
  EXPECT_TRUE(algo::offset_type_from_slf(0, t));
  EXPECT_EQ(t, OffsetType::Angular);  // SLF_OFFSET_ANGULAR, the default
  EXPECT_TRUE(algo::offset_type_from_slf(2, t));
  EXPECT_EQ(t, OffsetType::Perforated);
  EXPECT_FALSE(algo::offset_type_from_slf(3, t));
  EXPECT_FALSE(algo::offset_type_from_slf(-1, t));
  EXPECT_EQ(t, OffsetType::Perforated);  // unchanged on failure
}

TEST(OffsetInput, EmptyAndDegenerateInputs) {
  Offsetter o;
  o.rebuild(qe::Mesh{}, OffsetType::Perforated, 0.2, 0.1);
  EXPECT_EQ(o.result().vertex_count(), 0u);
  EXPECT_EQ(o.result().facet_count(), 0u);
  o.update(qe::Mesh{}, 0.3, 0.1);
  // Zero height: still closed and consistent (coincident layers).
  for (OffsetType type : {OffsetType::Angular, OffsetType::Rounded, OffsetType::Perforated}) {
    Offsetter z;
    z.rebuild(grid_mesh(2, 2), type, 0.0, 0.0);
    EXPECT_TRUE(qe::check_mesh(z.result()).empty());
    EXPECT_EQ(qe::topology(z.result()).boundary_edges, 0u);
  }
  // A zero-area triangle in the input: normals fall back, no NaN.
  qe::PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  s.add_facet({0, 1, 3});
  s.add_facet({1, 2, 3});
  s.add_facet({0, 2, 1});  // collinear: folded under the other two
  Offsetter d;
  d.rebuild(build(s), OffsetType::Angular, 0.2, 0.1);
  for (const glm::dvec3& p : d.result().position)
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

// Above the two-thread thresholds (20k items) the per-frame loops split in halves; the
// result must be the one a single thread gives (up to summation order), on a curved
// input where a lost half of a vertex's normal sum would tilt its normal.
TEST(OffsetThreads, TwoThreadsGiveTheSingleThreadResult) {
  qe::Mesh input = grid_mesh(160, 140);  // 22,400 facets
  for (auto& p : input.position) p.z = 3.0 * std::sin(0.05 * p.x) * std::cos(0.07 * p.y);
  bool& allowed = util::second_thread_allowed();
  const bool saved = allowed;
  for (OffsetType type : {OffsetType::Angular, OffsetType::Perforated}) {
    SCOPED_TRACE(static_cast<int>(type));
    Offsetter one, two;
    one.set_auto_check_limit(0);
    two.set_auto_check_limit(0);
    qe::Mesh moved = input;
    for (auto& p : moved.position) p.z += 0.01 * std::sin(p.x + p.y);
    allowed = false;
    one.rebuild(input, type, 0.2, 0.1);
    one.update(moved, 0.2, 0.1);
    allowed = true;
    two.rebuild(input, type, 0.2, 0.1);
    two.update(moved, 0.2, 0.1);
    allowed = saved;
    ASSERT_EQ(one.result().vertex_count(), two.result().vertex_count());
    ASSERT_EQ(one.result().facet_count(), two.result().facet_count());
    EXPECT_EQ(one.stats().topology_builds, two.stats().topology_builds);
    double worst = 0;
    for (size_t v = 0; v < one.result().position.size(); ++v)
      worst = std::max(worst, glm::length(one.result().position[v] - two.result().position[v]));
    EXPECT_LT(worst, 1e-12);
  }
}

}  // namespace
}  // namespace slv::test
