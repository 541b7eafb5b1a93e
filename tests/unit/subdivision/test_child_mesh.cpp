// The last level's mesh written straight from its parent (primal_child_mesh) must be
// the very mesh that splitting the level and converting it (split_primal +
// level_to_mesh) gives: same origin and Onext for every quarter-edge, same holes and
// attributes. Closed, open, creased and mixed-face inputs, both splits.
#include <gtest/gtest.h>

#include <algorithm>

#include "algorithms/subdivision/control_level.h"
#include "algorithms/subdivision/level_mesh.h"
#include "algorithms/subdivision/primal_child_mesh.h"
#include "algorithms/subdivision/primal_scheme.h"
#include "quadedge/checks.h"
#include "same_mesh.h"
#include "shapes.h"

namespace slv {
namespace {

using namespace algo::subdiv;

// `direct` is reused from call to call, as the Subdivider reuses its result: stale
// arrays of another shape, or of the same shape at the same size, must not leak through.
void expect_same_meshes(const qe::PolygonSoup& soup, Split split, int levels, qe::Mesh& direct) {
  ControlLevelReport rep;
  Level p = control_level(test::to_mesh(soup), algo::BoundaryInterpolation::EdgeOnly, split == Split::Triangle, rep);
  for (int l = 1; l < levels; ++l) {  // a few ordinary splits first: sharpness decays on the way
    Level c;
    split_primal(p, split, c);
    p = std::move(c);
  }
  Level child;
  split_primal(p, split, child);
  qe::Mesh via_level;
  std::string warning;
  ASSERT_TRUE(level_to_mesh(child, via_level, warning).empty());
  build_incidence(p);
  ASSERT_TRUE(primal_child_mesh(p, split, direct));
  const auto problems = qe::check_mesh(direct);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  test::expect_same_mesh(direct, via_level);
}

TEST(SubdivisionChildMesh, QuadSplitEqualsLevelMesh) {
  qe::PolygonSoup creased = test::torus(8, 6);
  creased.edge_tags = {{0, 6, 2.5f}, {6, 12, 10.0f}, {12, 18, 0.5f}};
  creased.vertex_corner.assign(creased.positions.size(), 0);
  creased.vertex_corner[30] = 1;
  qe::Mesh reused;
  for (const auto& soup : {creased, test::open_grid(3), test::prism(5), test::genus2(), test::seed_tetrahedron(),
                           test::fan_disk(5)})
    for (int levels : {1, 2, 3, 3}) expect_same_meshes(soup, Split::Quad, levels, reused);
}

TEST(SubdivisionChildMesh, TriangleSplitEqualsLevelMesh) {
  qe::Mesh reused = test::to_mesh(test::cube());  // not one of ours to start with
  for (const auto& soup : {test::octahedron(), test::triangulated(test::open_grid(3)), test::regular_triangle_grid(4),
                           test::triangulated(test::genus2()), test::seed_tetrahedron()})
    for (int levels : {1, 2, 3, 3}) expect_same_meshes(soup, Split::Triangle, levels, reused);
}

// split_primal finds the child's incidence by place; it must list, per vertex, the
// same edges and faces as build_incidence's counting sort.
void expect_incidence_as_counted(const qe::PolygonSoup& soup, Split split) {
  ControlLevelReport rep;
  Level p = control_level(test::to_mesh(soup), algo::BoundaryInterpolation::EdgeOnly, split == Split::Triangle, rep);
  build_incidence(p);
  for (int l = 0; l < 3; ++l) {
    Level c;
    split_primal(p, split, c);
    Level counted = c;
    build_incidence(counted);
    ASSERT_EQ(c.vedge_begin, counted.vedge_begin);
    ASSERT_EQ(c.vface_begin, counted.vface_begin);
    for (uint32_t v = 0; v < c.vertex_count; ++v) {
      auto sorted = [](const std::vector<uint32_t>& a, uint32_t b, uint32_t e) {
        std::vector<uint32_t> x(a.begin() + b, a.begin() + e);
        std::sort(x.begin(), x.end());
        return x;
      };
      ASSERT_EQ(sorted(c.vedges, c.vedge_begin[v], c.vedge_begin[v + 1]),
                sorted(counted.vedges, c.vedge_begin[v], c.vedge_begin[v + 1])) << "level " << l + 1 << " vertex " << v;
      ASSERT_EQ(sorted(c.vfaces, c.vface_begin[v], c.vface_begin[v + 1]),
                sorted(counted.vfaces, c.vface_begin[v], c.vface_begin[v + 1])) << "level " << l + 1 << " vertex " << v;
    }
    p = std::move(c);
  }
}

// Without lists (what a smooth closed last parent level gets): the offsets and each
// vertex's first edge as the full split gives them; complete_incidence then fills in
// the very lists the full split writes.
void expect_partial_then_complete(const qe::PolygonSoup& soup, Split split) {
  ControlLevelReport rep;
  Level p = control_level(test::to_mesh(soup), algo::BoundaryInterpolation::EdgeOnly, split == Split::Triangle, rep);
  build_incidence(p);
  for (int l = 0; l < 3; ++l) {
    Level full, partial;
    split_primal(p, split, full);
    split_primal(p, split, partial, false);
    EXPECT_FALSE(full.partial_incidence);
    ASSERT_TRUE(partial.partial_incidence);
    ASSERT_EQ(partial.vedge_begin, full.vedge_begin);
    ASSERT_EQ(partial.vface_begin, full.vface_begin);
    for (uint32_t v = 0; v < full.vertex_count; ++v)
      if (full.valence(v) > 0) {
        ASSERT_EQ(partial.vedges[partial.vedge_begin[v]], full.vedges[full.vedge_begin[v]]);
      }
    complete_incidence(p, split, partial);
    EXPECT_FALSE(partial.partial_incidence);
    ASSERT_EQ(partial.vedges, full.vedges);
    ASSERT_EQ(partial.vfaces, full.vfaces);
    p = std::move(full);
  }
}

TEST(SubdivisionChildMesh, PartialIncidenceCompletesToTheFullLists) {
  for (const auto& soup : {test::torus(6, 5), test::genus2(), test::open_grid(3), test::prism(5)})
    expect_partial_then_complete(soup, Split::Quad);
  for (const auto& soup : {test::octahedron(), test::triangulated(test::torus(6, 5))})
    expect_partial_then_complete(soup, Split::Triangle);
}

TEST(SubdivisionChildMesh, IncidenceByPlaceEqualsCounted) {
  for (const auto& soup : {test::open_grid(3), test::prism(5), test::genus2(), test::seed_tetrahedron(), test::cube()})
    expect_incidence_as_counted(soup, Split::Quad);
  for (const auto& soup : {test::octahedron(), test::triangulated(test::open_grid(3)), test::seed_tetrahedron()})
    expect_incidence_as_counted(soup, Split::Triangle);
}

// The splits promise a fixed direction for every corner's edge (Level::corner_layout),
// which the next split and the mesh writer use instead of reading the edge's vertices:
// it must be what the edges say, at every level.
void expect_corner_layout(const qe::PolygonSoup& soup, Split split) {
  ControlLevelReport rep;
  Level p = control_level(test::to_mesh(soup), algo::BoundaryInterpolation::EdgeOnly, split == Split::Triangle, rep);
  build_incidence(p);
  EXPECT_EQ(p.corner_layout, Level::CornerLayout::Unknown);
  for (int l = 1; l <= 3; ++l) {
    Level c;
    split_primal(p, split, c);
    ASSERT_EQ(c.corner_layout, split == Split::Quad ? Level::CornerLayout::QuadSplit : Level::CornerLayout::TriangleSplit);
    Level unknown_layout = c;
    unknown_layout.corner_layout = Level::CornerLayout::Unknown;
    for (uint32_t f = 0; f < c.face_count(); ++f)
      for (uint32_t k = c.face_begin[f]; k < c.face_begin[f + 1]; ++k) {
        const uint32_t e = c.face_edges[k], v = c.face_verts[k];
        const uint32_t next = c.face_verts[k + 1 == c.face_begin[f + 1] ? c.face_begin[f] : k + 1];
        ASSERT_EQ(enters_corner(c.corner_layout, k), c.edge_verts[2 * e] != v) << "level " << l << " corner " << k;
        ASSERT_EQ(half_leaving(c, k), half_leaving(unknown_layout, k));
        ASSERT_EQ(half_entering(c, k, next), half_entering(unknown_layout, k, next));
      }
    p = std::move(c);
  }
}

TEST(SubdivisionChildMesh, CornerLayoutIsWhatTheEdgesSay) {
  for (const auto& soup : {test::open_grid(3), test::prism(5), test::genus2(), test::seed_tetrahedron(), test::cube()})
    expect_corner_layout(soup, Split::Quad);
  for (const auto& soup : {test::octahedron(), test::triangulated(test::open_grid(3)), test::seed_tetrahedron()})
    expect_corner_layout(soup, Split::Triangle);
}

// A parent with faces dropped as holes is not for the direct path (the builder drops
// them); the caller falls back.
TEST(SubdivisionChildMesh, RefusesHoles) {
  ControlLevelReport rep;
  Level p = control_level(test::to_mesh(test::open_grid(3)), algo::BoundaryInterpolation::None, false, rep);
  qe::Mesh m;
  EXPECT_FALSE(primal_child_mesh(p, Split::Quad, m));
}

}  // namespace
}  // namespace slv
