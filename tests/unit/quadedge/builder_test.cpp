// build_mesh on well-formed inputs: exact counts and invariants.
#include <gtest/gtest.h>

#include <set>

#include "quadedge/builder.h"
#include "quadedge/checks.h"
#include "quadedge/traverse.h"
#include "shapes.h"

namespace slv::qe {
namespace {

void expect_consistent(const Mesh& m) {
  const auto errs = check_mesh(m);
  EXPECT_TRUE(errs.empty()) << errs.front();
}

struct Counts { size_t v, e, f, holes; long genus; size_t components; };

void expect_counts(const Mesh& m, Counts c) {
  const Topology t = topology(m);
  EXPECT_EQ(t.vertices - t.isolated_vertices, c.v);
  EXPECT_EQ(t.edges, c.e);
  EXPECT_EQ(t.facets, c.f);
  EXPECT_EQ(t.holes, c.holes);
  EXPECT_EQ(t.genus, c.genus);
  EXPECT_EQ(t.components.size(), c.components);
  EXPECT_TRUE(t.orientable);
}

TEST(Builder, SeedTetrahedron) {
  PolygonSoup s = test::seed_tetrahedron();
  s.vertex_corner = {1, 0, 0, 0};
  s.edge_tags = {{0, 1, 0.0f}, {0, 2, 2.0f}, {0, 3, 1e30f}};
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_TRUE(r.ok()) << r.summary();
  EXPECT_EQ(r.boundary_edges, 0u);
  expect_consistent(m);
  expect_counts(m, {4, 6, 4, 0, 0, 1});
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_EQ(m.vertex_corner[0], 1);
  EXPECT_EQ(m.edge_sharpness[edge_of(find_edge(m, 0, 1))], 0.0f);
  EXPECT_EQ(m.edge_sharpness[edge_of(find_edge(m, 0, 2))], 2.0f);
  EXPECT_EQ(m.edge_sharpness[edge_of(find_edge(m, 3, 0))], 1e30f);
  EXPECT_EQ(m.edge_sharpness[edge_of(find_edge(m, 1, 2))], 0.0f);
  // Facet loops are the soup's loops, in order.
  const QEdge e = m.face_edge(0);
  EXPECT_EQ(m.org(e), 1u);
  EXPECT_EQ(m.org(m.lnext(e)), 0u);
  EXPECT_EQ(m.org(m.lnext(m.lnext(e))), 2u);
  for (Index v = 0; v < 4; ++v) EXPECT_EQ(valence(m, v), 3u);
}

TEST(Builder, ClosedSolids) {
  Mesh m;
  EXPECT_TRUE(build_mesh(test::cube(), m).ok());
  expect_consistent(m);
  expect_counts(m, {8, 12, 6, 0, 0, 1});
  EXPECT_TRUE(build_mesh(test::octahedron(), m).ok());
  expect_consistent(m);
  expect_counts(m, {6, 12, 8, 0, 0, 1});
  for (Index v = 0; v < 6; ++v) EXPECT_EQ(valence(m, v), 4u);
}

TEST(Builder, SingleQuadHasOneHole) {
  Mesh m;
  const BuildReport r = build_mesh(test::grid(1, 1), m);
  EXPECT_EQ(r.boundary_edges, 4u);
  EXPECT_EQ(r.holes, 1u);
  EXPECT_EQ(r.boundary_facets, std::vector<uint32_t>{0});
  expect_consistent(m);
  expect_counts(m, {4, 4, 1, 1, 0, 1});
  EXPECT_EQ(euler_characteristic(m, false), 1);  // a disk
  const auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);
  for (QEdge e : loops[0]) EXPECT_TRUE(m.is_boundary_edge(edge_of(e)));
  // The hole runs the other way round: its first edge is the reverse of a facet edge.
  EXPECT_FALSE(m.is_hole(m.right(loops[0][0])));
}

TEST(Builder, OpenGrid) {
  Mesh m;
  const BuildReport r = build_mesh(test::grid(3, 2), m);
  EXPECT_EQ(r.boundary_edges, 10u);
  EXPECT_EQ(r.boundary_facets.size(), 6u);
  expect_consistent(m);
  expect_counts(m, {12, 17, 6, 1, 0, 1});
  size_t boundary_vertices = 0;
  for (Index v = 0; v < m.vertex_count(); ++v) boundary_vertices += is_boundary_vertex(m, v);
  EXPECT_EQ(boundary_vertices, 10u);
  EXPECT_EQ(valence(m, 5), 4u);  // interior
  EXPECT_EQ(valence(m, 0), 2u);  // corner
}

TEST(Builder, MultiPatch) {
  PolygonSoup s = test::cube();
  PolygonSoup g = test::grid(2, 2);
  const uint32_t base = uint32_t(s.positions.size());
  for (auto p : g.positions) s.positions.push_back(p + glm::dvec3(5, 0, 0));
  for (size_t f = 0; f < g.facet_count(); ++f) {
    std::vector<uint32_t> vs;
    for (uint32_t i = g.facet_start[f]; i < g.facet_start[f + 1]; ++i) vs.push_back(g.facet_vertices[i] + base);
    s.add_facet(vs.data(), vs.size());
  }
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_EQ(r.boundary_edges, 8u);
  expect_consistent(m);
  expect_counts(m, {17, 24, 10, 1, 0, 2});
  const Topology t = topology(m);
  EXPECT_EQ(t.components[0].euler(), 2);
  EXPECT_EQ(t.components[1].facets, 4u);
  EXPECT_EQ(t.components[1].holes, 1u);
}

TEST(Builder, Torus) {
  PolygonSoup s;
  test::add_torus(s, 5, 4);
  Mesh m;
  EXPECT_TRUE(build_mesh(s, m).ok());
  expect_consistent(m);
  expect_counts(m, {20, 40, 20, 0, 1, 1});
  EXPECT_EQ(euler_characteristic(m), 0);
}

// Two quad tori with one quad removed from each, glued along the square holes.
TEST(Builder, GenusTwo) {
  const int n = 4, mm = 3;
  PolygonSoup a;
  test::add_torus(a, n, mm);
  PolygonSoup b;
  test::add_torus(b, n, mm, {10, 0, 0});
  PolygonSoup s;
  s.positions = a.positions;
  s.positions.insert(s.positions.end(), b.positions.begin(), b.positions.end());
  // a's facet 0 is (a0 a1 a2 a3); b's facet 0 (b0 b1 b2 b3) is glued as (a0 a3 a2 a1).
  const uint32_t* qa = &a.facet_vertices[a.facet_start[0]];
  const uint32_t* qb = &b.facet_vertices[b.facet_start[0]];
  auto map_b = [&](uint32_t v) {
    const uint32_t glue[4] = {qa[0], qa[3], qa[2], qa[1]};
    for (int i = 0; i < 4; ++i)
      if (v == qb[i]) return glue[i];
    return v + uint32_t(a.positions.size());
  };
  for (size_t f = 1; f < a.facet_count(); ++f) s.add_facet(&a.facet_vertices[a.facet_start[f]], 4);
  for (size_t f = 1; f < b.facet_count(); ++f) {
    uint32_t q[4];
    for (int i = 0; i < 4; ++i) q[i] = map_b(b.facet_vertices[b.facet_start[f] + i]);
    s.add_facet(q, 4);
  }
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_TRUE(r.ok()) << r.summary();
  EXPECT_EQ(r.boundary_edges, 0u);
  expect_consistent(m);
  const int nm = n * mm;
  expect_counts(m, {size_t(2 * nm - 4), size_t(4 * nm - 4), size_t(2 * nm - 2), 0, 2, 1});
  EXPECT_EQ(topology(m).isolated_vertices, 4u);  // b's four glued-away vertices
  EXPECT_EQ(euler_characteristic(m), -2);
}

TEST(Builder, FacetSurfacesAndAttributesCarried) {
  PolygonSoup s = test::cube();
  s.facet_surface = {0, 1, 2, 3, 4, 5};
  s.normals.assign(8, glm::dvec3(0, 0, 1));
  s.vertex_sharpness.assign(8, 0.0f);
  s.vertex_sharpness[7] = 2.5f;
  Mesh m;
  build_mesh(s, m);
  for (Index f = 0; f < 6; ++f) EXPECT_EQ(m.face_surface[f], int32_t(f));
  EXPECT_EQ(m.normal.size(), 8u);
  EXPECT_EQ(m.vertex_sharpness[7], 2.5f);
}

TEST(Builder, MeshToSoupRoundTrip) {
  PolygonSoup s = test::seed_tetrahedron();
  s.edge_tags = {{0, 2, 2.0f}};
  Mesh m;
  build_mesh(s, m);
  const PolygonSoup back = mesh_to_soup(m);
  EXPECT_EQ(back.facet_start, s.facet_start);
  EXPECT_EQ(back.facet_vertices, s.facet_vertices);
  ASSERT_EQ(back.edge_tags.size(), 1u);
  EXPECT_EQ(std::set<uint32_t>({back.edge_tags[0].v0, back.edge_tags[0].v1}), std::set<uint32_t>({0, 2}));
  Mesh m2;
  EXPECT_TRUE(build_mesh(back, m2).ok());
  expect_counts(m2, {4, 6, 4, 0, 0, 1});
}

TEST(Builder, UpdatePositionsKeepsTopology) {
  PolygonSoup s = test::cube();
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  for (auto& p : s.positions) p *= 2.0;
  const size_t edges = m.edge_count();
  update_positions(s, r, m);
  EXPECT_EQ(m.position[7], glm::dvec3(2, 2, 2));
  EXPECT_EQ(m.edge_count(), edges);
}

TEST(Builder, EmptySoup) {
  Mesh m;
  const BuildReport r = build_mesh(PolygonSoup{}, m);
  EXPECT_EQ(m.vertex_count(), 0u);
  EXPECT_EQ(m.edge_count(), 0u);
  EXPECT_EQ(m.face_count(), 0u);
  EXPECT_TRUE(r.ok());
  expect_consistent(m);
}

}  // namespace
}  // namespace slv::qe
