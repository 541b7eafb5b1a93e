// Exact element counts, closedness, orientation and Euler characteristic of each offset
// type on a quad, a cube, an open grid and the octahedron.
//
// With V, E, F the input's vertices, edges and facets, C its facet corners, B its
// boundary edges (= boundary corners) and S the rim segments (2 angular, 8 rounded):
//   ANGULAR/ROUNDED  V' = 2V + (S-1)B   E' = 2E + (S-1)B + S B   F' = 2F + S B
//   PERFORATED       V' = 2V + 2C       E' = 2E + 5C + B         F' = 3C + B
// (every facet holed; a solid facet contributes two facets and no corners instead).
#include <gtest/gtest.h>

#include "algorithms/offset/offset.h"
#include "test_meshes.h"

namespace slv::test {
namespace {

using algo::OffsetType;
using algo::Offsetter;

struct Counts {
  size_t v, e, f;
};

void expect_closed_counts(const qe::Mesh& m, Counts c, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(m.vertex_count(), c.v);
  EXPECT_EQ(m.edge_count(), c.e);
  EXPECT_EQ(m.facet_count(), c.f);
  const auto problems = qe::check_mesh(m);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems[0]);
  const qe::Topology t = qe::topology(m);
  EXPECT_EQ(t.boundary_edges, 0u);  // closed: every edge has two facets
  EXPECT_EQ(t.holes, 0u);
  EXPECT_EQ(t.isolated_vertices, 0u);
}

Counts slab(size_t V, size_t E, size_t F, size_t B, size_t S) {
  return {2 * V + (S - 1) * B, 2 * E + (S - 1) * B + S * B, 2 * F + S * B};
}
Counts perforated(size_t V, size_t E, size_t C, size_t B) {
  return {2 * V + 2 * C, 2 * E + 5 * C + B, 3 * C + B};
}

Offsetter run(const qe::Mesh& in, OffsetType type, double h, double w) {
  Offsetter o;
  o.rebuild(in, type, h, w);
  EXPECT_TRUE(o.build_report().ok()) << o.build_report().summary();
  return o;
}

TEST(OffsetCounts, Quad) {
  const qe::Mesh q = quad_mesh();
  expect_closed_counts(run(q, OffsetType::Angular, 0.2, 0.1).result(), slab(4, 4, 1, 4, 2),
                       "angular");
  EXPECT_EQ(slab(4, 4, 1, 4, 2).v, 12u);  // the formula, spelled out once
  expect_closed_counts(run(q, OffsetType::Rounded, 0.2, 0.1).result(),
                       slab(4, 4, 1, 4, algo::kRoundedSegments), "rounded");
  expect_closed_counts(run(q, OffsetType::Perforated, 0.2, 0.1).result(),
                       perforated(4, 4, 4, 4), "perforated");
}

TEST(OffsetCounts, Cube) {
  const qe::Mesh c = cube_mesh();
  expect_closed_counts(run(c, OffsetType::Angular, 0.2, 0.1).result(), {16, 24, 12},
                       "angular");
  expect_closed_counts(run(c, OffsetType::Rounded, 0.2, 0.1).result(), {16, 24, 12},
                       "rounded");
  expect_closed_counts(run(c, OffsetType::Perforated, 0.2, 0.3).result(),
                       perforated(8, 12, 24, 0), "perforated");
}

TEST(OffsetCounts, OpenGrid) {
  const qe::Mesh g = grid_mesh(3, 2);  // V 12, E 17, F 6, 10 boundary edges, 24 corners
  ASSERT_EQ(g.edge_count(), 17u);
  expect_closed_counts(run(g, OffsetType::Angular, 0.2, 0.1).result(),
                       slab(12, 17, 6, 10, 2), "angular");
  expect_closed_counts(run(g, OffsetType::Rounded, 0.2, 0.1).result(),
                       slab(12, 17, 6, 10, algo::kRoundedSegments), "rounded");
  expect_closed_counts(run(g, OffsetType::Perforated, 0.2, 0.1).result(),
                       perforated(12, 17, 24, 10), "perforated");
}

TEST(OffsetCounts, Octahedron) {
  const qe::Mesh o = octahedron_mesh();
  expect_closed_counts(run(o, OffsetType::Angular, 0.2, 0.1).result(), {12, 24, 16},
                       "angular");
  expect_closed_counts(run(o, OffsetType::Rounded, 0.2, 0.1).result(), {12, 24, 16},
                       "rounded");
  expect_closed_counts(run(o, OffsetType::Perforated, 0.2, 0.1).result(),
                       perforated(6, 12, 24, 0), "perforated");
}

TEST(OffsetTopology, AngularOfClosedGenus0IsTwoSpheres) {
  for (const qe::Mesh& in : {cube_mesh(), octahedron_mesh()}) {
    const qe::Topology t = qe::topology(run(in, OffsetType::Angular, 0.2, 0).result());
    ASSERT_EQ(t.components.size(), 2u);
    for (const auto& c : t.components) EXPECT_EQ(c.euler(), 2);
    EXPECT_EQ(qe::euler_characteristic(run(in, OffsetType::Angular, 0.2, 0).result()), 4);
  }
}

TEST(OffsetTopology, PerforatedOfClosedGenus0HasGenusFMinus1) {
  const qe::Mesh cube = cube_mesh(), octa = octahedron_mesh();
  const struct {
    const qe::Mesh* in;
    double width;
    long facets;
  } cases[] = {{&cube, 0.3, 6}, {&octa, 0.1, 8}};
  for (const auto& c : cases) {
    const qe::Topology t = qe::topology(run(*c.in, OffsetType::Perforated, 0.2, c.width).result());
    ASSERT_EQ(t.components.size(), 1u);
    EXPECT_EQ(t.components[0].genus(), c.facets - 1);
    EXPECT_EQ(t.components[0].euler(), 2 - 2 * (c.facets - 1));
  }
}

TEST(OffsetTopology, OpenInputsGiveOneClosedSlab) {
  for (OffsetType type : {OffsetType::Angular, OffsetType::Rounded}) {
    const qe::Topology t = qe::topology(run(grid_mesh(3, 2), type, 0.2, 0.1).result());
    ASSERT_EQ(t.components.size(), 1u);
    EXPECT_EQ(t.components[0].euler(), 2);  // a sphere
  }
  // A perforated grid of 6 quads: a closed surface with 6 tunnels.
  const qe::Topology t =
      qe::topology(run(grid_mesh(3, 2), OffsetType::Perforated, 0.2, 0.1).result());
  ASSERT_EQ(t.components.size(), 1u);
  EXPECT_EQ(t.components[0].genus(), 6);
}

// Outward orientation: the closed results enclose positive volume, and for the cube's
// angular offset exactly the shell between the two offset cubes (the corner normals
// are the diagonals, so each corner moves by h/2 / sqrt(3) along every axis).
TEST(OffsetOrientation, EnclosedVolumeIsPositiveAndExact) {
  const double h = 0.2, d = h / 2 / std::sqrt(3.0);
  const double expected = std::pow(2 + 2 * d, 3) - std::pow(2 - 2 * d, 3);
  EXPECT_NEAR(signed_volume(run(cube_mesh(), OffsetType::Angular, h, 0).result()), expected,
              1e-12);
  for (OffsetType type : {OffsetType::Angular, OffsetType::Rounded, OffsetType::Perforated}) {
    EXPECT_GT(signed_volume(run(octahedron_mesh(), type, 0.2, 0.1).result()), 0);
    EXPECT_GT(signed_volume(run(grid_mesh(3, 2), type, 0.2, 0.1).result()), 0);
  }
  // The angular slab of the planar 3x2 grid: at height z its cross-section is the
  // rectangle offset (mitred) by t = w (1 - 2|z|/h), so the volume is
  // h * integral_0^1 (3 + 2t)(2 + 2t) du with t = w (1 - u) = h (6 + 5w + 4w^2/3).
  const double w = 0.1;
  EXPECT_NEAR(signed_volume(run(grid_mesh(3, 2), OffsetType::Angular, h, w).result()),
              h * (6 + 5 * w + 4 * w * w / 3), 1e-12);
}

}  // namespace
}  // namespace slv::test
