// Position-only updates: update_positions after moving control points equals a full
// rebuild to 1e-12, for every scheme, with and without threads, and topology_builds
// does not grow while only positions change.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "algorithms/subdivision/subdivision.h"
#include "quadedge/checks.h"
#include "same_mesh.h"
#include "shapes.h"

namespace slv {
namespace {

using algo::BoundaryInterpolation;
using algo::Scheme;

std::vector<glm::dvec3> moved(const std::vector<glm::dvec3>& p, double t) {
  std::vector<glm::dvec3> q = p;
  for (size_t i = 0; i < q.size(); ++i)
    q[i] += glm::dvec3(0.3 * std::sin(t + i), 0.2 * std::cos(2 * t + i), 0.1 * std::sin(3 * t * i));
  return q;
}

TEST(SubdivisionIncremental, UpdateEqualsRebuildAllSchemes) {
  qe::PolygonSoup creased = test::torus(8, 6);
  creased.edge_tags = {{0, 6, 1.5f}, {6, 12, 10.0f}, {12, 18, 0.5f}};
  creased.vertex_corner.assign(creased.positions.size(), 0);
  creased.vertex_corner[30] = 1;
  for (int si = 0; si <= 6; ++si) {
    const Scheme s = static_cast<Scheme>(si);
    // (The plain torus is smooth and closed: Catmull-Clark and Loop then defer the last
    // parent level's incidence lists and every table to the first update.)
    for (const auto& soup : {creased, test::open_grid(3), test::torus(8, 6)}) {
      SCOPED_TRACE(algo::scheme_name(s));
      qe::Mesh control = test::to_mesh(soup);
      algo::Subdivider inc;
      inc.rebuild(control, {s, 3, BoundaryInterpolation::EdgeOnly});
      ASSERT_EQ(inc.stats().topology_builds, 1u);
      for (int round = 1; round <= 3; ++round) {
        control.position = moved(soup.positions, round);
        inc.update_positions(control.position);
        algo::Subdivider full;
        full.rebuild(control, {s, 3, BoundaryInterpolation::EdgeOnly});
        ASSERT_EQ(inc.result().vertex_count(), full.result().vertex_count());
        for (size_t i = 0; i < full.result().vertex_count(); ++i)
          ASSERT_LE(glm::length(inc.result().position[i] - full.result().position[i]), 1e-12);
      }
      EXPECT_EQ(inc.stats().topology_builds, 1u);
      EXPECT_EQ(inc.stats().geometry_updates, 3u);
    }
  }
}

// Catmull-Clark and Loop evaluate a rebuild's points without tables; the first position
// update writes them (once), later updates only sweep them, a rebuild makes them pending
// again. The other schemes write theirs with the rebuild.
TEST(SubdivisionIncremental, TablesAreWrittenByTheFirstUpdate) {
  const qe::PolygonSoup torus = test::torus(8, 6);
  for (Scheme s : {Scheme::CatmullClark, Scheme::Loop, Scheme::Zorin, Scheme::DooSabin}) {
    SCOPED_TRACE(algo::scheme_name(s));
    const bool direct = s == Scheme::CatmullClark || s == Scheme::Loop;
    qe::Mesh control = test::to_mesh(torus);
    algo::Subdivider sub;
    sub.rebuild(control, {s, 3, BoundaryInterpolation::EdgeOnly});
    EXPECT_EQ(sub.stats().table_builds, direct ? 0u : 1u);
    for (int round = 1; round <= 3; ++round) {
      control.position = moved(torus.positions, round);
      sub.update_positions(control.position);
      EXPECT_EQ(sub.stats().table_builds, 1u);
    }
    sub.rebuild(control, {s, 2, BoundaryInterpolation::EdgeOnly});
    sub.update_positions(moved(torus.positions, 4));
    EXPECT_EQ(sub.stats().table_builds, 2u);
    EXPECT_EQ(sub.stats().topology_builds, 2u);
  }
}

// A rebuild on the control topology of the one before keeps the control level's edge
// pairing and incidence; the result must be what a fresh Subdivider gives, through
// sharpness, scheme, level and boundary-mode changes, and a changed topology must not
// be taken for the old one.
TEST(SubdivisionIncremental, RebuildOnTheSameTopologyEqualsAFreshOne) {
  qe::PolygonSoup soup = test::torus(8, 6);
  qe::Mesh control = test::to_mesh(soup);
  algo::Subdivider kept;
  auto expect_fresh = [&](const algo::SubdivisionOptions& o, bool reuse) {
    kept.rebuild(control, o);
    EXPECT_EQ(kept.stats().control_topology_kept, reuse);
    algo::Subdivider fresh;
    fresh.rebuild(control, o);
    EXPECT_FALSE(fresh.stats().control_topology_kept);
    ASSERT_EQ(kept.result().vertex_count(), fresh.result().vertex_count());
    EXPECT_EQ(kept.result().position, fresh.result().position);
    EXPECT_EQ(kept.result().edge_sharpness, fresh.result().edge_sharpness);
    EXPECT_EQ(kept.result().face_hole, fresh.result().face_hole);
  };
  expect_fresh({Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly}, false);
  for (size_t e = 0; e < 6; ++e) control.edge_sharpness[e] = 2.5f;  // a sharpness slider
  expect_fresh({Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly}, true);
  expect_fresh({Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly}, true);
  expect_fresh({Scheme::DooSabin, 2, BoundaryInterpolation::EdgeOnly}, true);
  expect_fresh({Scheme::Loop, 2, BoundaryInterpolation::EdgeOnly}, false);  // triangulated: other loops
  expect_fresh({Scheme::Loop, 2, BoundaryInterpolation::EdgeOnly}, true);
  for (size_t e = 0; e < 6; ++e) control.edge_sharpness[e] = 0.0f;  // and back
  expect_fresh({Scheme::Loop, 2, BoundaryInterpolation::EdgeOnly}, true);
  control = test::to_mesh(test::open_grid(3));                                 // another topology
  expect_fresh({Scheme::Loop, 2, BoundaryInterpolation::EdgeOnly}, false);
  expect_fresh({Scheme::Loop, 2, BoundaryInterpolation::None}, true);
  expect_fresh({Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeAndCorner}, false);
  expect_fresh({Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeAndCorner}, true);
}

TEST(SubdivisionIncremental, ThreadCountDoesNotChangeResults) {
  // Big enough that the last level's sweep is split between two threads.
  const qe::Mesh control = test::to_mesh(test::torus(48, 32));
  algo::Subdivider one, two;
  one.set_threads(1);
  two.set_threads(2);
  one.rebuild(control, {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});
  two.rebuild(control, {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});
  ASSERT_GT(two.result().vertex_count(), 70000u);
  ASSERT_EQ(one.result().position, two.result().position);  // bit for bit
  const auto p = moved(control.position, 0.7);
  one.update_positions(p);
  two.update_positions(p);
  EXPECT_EQ(one.result().position, two.result().position);
}

TEST(SubdivisionIncremental, WrongSizeIsReportedAndIgnored) {
  const qe::Mesh control = test::to_mesh(test::cube());
  algo::Subdivider s;
  s.rebuild(control, {Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly});
  const auto before = s.result().position;
  s.update_positions(std::vector<glm::dvec3>(3, glm::dvec3(1.0)));
  EXPECT_EQ(s.result().position, before);
  ASSERT_FALSE(s.warnings().empty());
  EXPECT_NE(s.warnings().back().find("3 positions for 8 control vertices"), std::string::npos);
  const size_t n = s.warnings().size();
  s.update_positions(std::vector<glm::dvec3>(3, glm::dvec3(1.0)));  // every frame: said once
  EXPECT_EQ(s.warnings().size(), n);
  EXPECT_EQ(s.stats().geometry_updates, 0u);
}

TEST(SubdivisionIncremental, LevelZeroIsTheControlMesh) {
  qe::Mesh control = test::to_mesh(test::cube());
  algo::Subdivider s;
  s.rebuild(control, {Scheme::DooSabin, 0, BoundaryInterpolation::EdgeOnly});
  EXPECT_EQ(s.result().position, control.position);
  EXPECT_EQ(s.result().facet_count(), 6u);
  control.position[3].x += 1.0;
  s.update_positions(control.position);
  EXPECT_EQ(s.result().position, control.position);
  EXPECT_EQ(s.stats().topology_builds, 1u);
}

// Two threads split the last level's rows, sweep and mesh in halves and run the split
// beside the rows on the level above: on an open grid with creases (boundary links,
// general rows among the fast ones) the mesh and the points must be those of one thread.
TEST(SubdivisionIncremental, TwoThreadsSameMeshOnOpenCreasedInput) {
  qe::PolygonSoup soup = test::open_grid(64);
  for (uint32_t i = 0; i + 1 < 60; ++i) soup.edge_tags.push_back({65 * 20 + i, 65 * 20 + i + 1, i % 3 == 0 ? 10.0f : 1.5f});
  soup.vertex_corner.assign(soup.positions.size(), 0);
  soup.vertex_corner[65 * 30 + 30] = 1;
  for (const auto& [scheme, input] : {std::pair{Scheme::CatmullClark, soup}, std::pair{Scheme::Loop, test::triangulated(soup)}}) {
    SCOPED_TRACE(algo::scheme_name(scheme));
    const qe::Mesh control = test::to_mesh(input);
    algo::Subdivider one, two;
    one.set_threads(1);
    two.set_threads(2);
    one.rebuild(control, {scheme, 3, BoundaryInterpolation::EdgeOnly});
    two.rebuild(control, {scheme, 3, BoundaryInterpolation::EdgeOnly});
    const qe::Mesh& a = one.result();
    const qe::Mesh& b = two.result();
    ASSERT_GT(a.vertex_count(), 65536u);
    EXPECT_EQ(one.stats().two_thread_levels, 0);
    EXPECT_GE(two.stats().two_thread_levels, 1);  // the comparison below is not one thread vs itself
    test::expect_same_mesh(a, b);
    const auto problems = qe::check_mesh(b);
    EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
    EXPECT_EQ(a.position, b.position);  // bit for bit
    const auto p = moved(control.position, 0.3);
    one.update_positions(p);
    two.update_positions(p);
    EXPECT_EQ(a.position, b.position);
  }
}

}  // namespace
}  // namespace slv
