// build_mesh on broken inputs: what it repairs, what it reports, and that it never
// produces an inconsistent mesh (random soups).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "quadedge/builder.h"
#include "quadedge/checks.h"
#include "quadedge/traverse.h"
#include "shapes.h"

namespace slv::qe {
namespace {

std::string first_error(const Mesh& m) {
  const auto e = check_mesh(m);
  return e.empty() ? std::string() : e.front();
}

TEST(Repair, FlippedFacetIsFlippedBack) {
  PolygonSoup s = test::cube();
  // Reverse facet 3.
  std::reverse(s.facet_vertices.begin() + s.facet_start[3], s.facet_vertices.begin() + s.facet_start[4]);
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_EQ(r.flipped_facets, std::vector<uint32_t>{3});
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(first_error(m), "");
  EXPECT_EQ(m.edge_count(), 12u);
  EXPECT_EQ(topology(m).genus, 0);
  EXPECT_NE(r.summary().find("1 facet flipped"), std::string::npos) << r.summary();
  // Facet 3 now runs the way its neighbours need: identical to the untouched cube's.
  Mesh ref;
  build_mesh(test::cube(), ref);
  std::vector<Index> got, want;
  for (QEdge e : lnext_orbit(m, m.face_edge(3))) got.push_back(m.org(e));
  for (QEdge e : lnext_orbit(ref, ref.face_edge(3))) want.push_back(ref.org(e));
  std::rotate(got.begin(), std::find(got.begin(), got.end(), want[0]), got.end());
  EXPECT_EQ(got, want);
}

TEST(Repair, MajorityOrientationWins) {
  PolygonSoup s = test::octahedron();
  // Reverse 5 of 8 facets: the other 3 are the minority and get flipped.
  for (int f = 0; f < 5; ++f)
    std::reverse(s.facet_vertices.begin() + s.facet_start[f], s.facet_vertices.begin() + s.facet_start[f + 1]);
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_EQ(r.flipped_facets, (std::vector<uint32_t>{5, 6, 7}));
  EXPECT_EQ(first_error(m), "");
  EXPECT_EQ(r.boundary_edges, 0u);
}

TEST(Repair, WithoutOrientationRepairConflictsAreCut) {
  PolygonSoup s = test::cube();
  std::reverse(s.facet_vertices.begin() + s.facet_start[0], s.facet_vertices.begin() + s.facet_start[1]);
  Mesh m;
  BuildOptions o;
  o.repair_orientation = false;
  const BuildReport r = build_mesh(s, m, o);
  EXPECT_TRUE(r.flipped_facets.empty());
  EXPECT_EQ(r.orientation_conflicts.size(), 5u);  // facet 0 and its four neighbours
  EXPECT_EQ(r.boundary_edges, 8u);                 // both sides of the 4 seams
  EXPECT_EQ(first_error(m), "");
}

TEST(Repair, MoebiusStripIsCutAndReported) {
  // A strip of 4 quads whose ends are glued with a half twist.
  PolygonSoup s;
  for (int i = 0; i < 4; ++i) {
    const double a = 3.14159265358979 * i / 4;
    s.positions.push_back({std::cos(2 * a), std::sin(2 * a), -0.2});
    s.positions.push_back({std::cos(2 * a), std::sin(2 * a), 0.2});
  }
  auto lo = [](int i) { return uint32_t(2 * (i % 4)); };
  for (int i = 0; i < 3; ++i) s.add_facet({lo(i), lo(i + 1), lo(i + 1) + 1, lo(i) + 1});
  s.add_facet({lo(3), 1, 0, lo(3) + 1});  // the twist: bottom meets top
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_FALSE(r.orientation_conflicts.empty());
  EXPECT_EQ(first_error(m), "");
  EXPECT_GT(r.boundary_edges, 4u);
}

TEST(Repair, ThreeFacetsOnOneEdge) {
  PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  s.add_facet({0, 1, 2});
  s.add_facet({1, 0, 3});
  s.add_facet({0, 1, 4});
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  ASSERT_EQ(r.nonmanifold_edges.size(), 1u);
  const NonManifoldEdge& e = r.nonmanifold_edges[0];
  EXPECT_EQ(e.v0, 0u);
  EXPECT_EQ(e.v1, 1u);
  EXPECT_EQ(e.facets, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(e.detached, std::vector<uint32_t>{2});
  // The detached triangle gets its own copies of vertices 0 and 1.
  EXPECT_EQ(r.vertex_source, (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(first_error(m), "");
  const Topology t = topology(m);
  EXPECT_EQ(t.vertices, 7u);
  EXPECT_EQ(t.edges, 8u);
  EXPECT_EQ(t.facets, 3u);
  EXPECT_EQ(t.holes, 2u);
  EXPECT_EQ(t.components.size(), 2u);
  EXPECT_EQ(m.position[5], m.position[0]);
  EXPECT_NE(r.summary().find("edge (0 1) has 3 facets"), std::string::npos) << r.summary();
}

TEST(Repair, BowTieVertexIsSplit) {
  PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  s.add_facet({0, 1, 2});
  s.add_facet({0, 3, 4});
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_EQ(r.vertex_source, std::vector<uint32_t>{0});
  EXPECT_EQ(first_error(m), "");
  const Topology t = topology(m);
  EXPECT_EQ(t.vertices, 6u);
  EXPECT_EQ(t.edges, 6u);
  EXPECT_EQ(t.holes, 2u);
  EXPECT_EQ(t.components.size(), 2u);
  // update_positions keeps the copy at its source's position.
  s.positions[0] = {0, 0, 3};
  update_positions(s, r, m);
  EXPECT_EQ(m.position[5], glm::dvec3(0, 0, 3));
}

TEST(Repair, DegenerateAndInvalidFacetsAreDropped) {
  PolygonSoup s = test::grid(1, 1);
  s.add_facet({0, 0, 1});    // 1: repeated vertex
  s.add_facet({0, 1});       // 2: too few
  s.add_facet({0, 1, 99});   // 3: index out of range
  s.add_facet({});           // 4: empty
  s.add_facet({1, 2, 1, 3}); // 5: repeated (not adjacent)
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_EQ(r.degenerate_facets, (std::vector<uint32_t>{1, 2, 4, 5}));
  EXPECT_EQ(r.invalid_facets, std::vector<uint32_t>{3});
  EXPECT_EQ(r.facets, 1u);
  EXPECT_EQ(r.face_facet[0], 0u);
  EXPECT_EQ(first_error(m), "");
}

TEST(Repair, BrokenOffsetsAreInvalidNotACrash) {
  PolygonSoup s = test::grid(1, 1);
  s.facet_start = {0, 4, 2, 100};  // facet 1 runs backwards, facet 2 past the end
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  EXPECT_EQ(r.invalid_facets, (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(first_error(m), "");
}

TEST(Repair, UnknownEdgeTagIsReported) {
  PolygonSoup s = test::grid(1, 1);
  s.edge_tags = {{0, 3, 1.0f}, {0, 1, 2.0f}, {0, 50, 1.0f}};  // a diagonal, an edge, out of range
  Mesh m;
  const BuildReport r = build_mesh(s, m);
  ASSERT_EQ(r.unknown_edge_tags.size(), 2u);
  EXPECT_EQ(r.unknown_edge_tags[0].v1, 3u);
  EXPECT_EQ(m.edge_sharpness[edge_of(find_edge(m, 1, 0))], 2.0f);
}

// Random soups: few vertices so that non-manifold edges, bow-ties, repeated vertices
// and conflicting orientations are all frequent. The mesh must always be consistent
// and the report's counts must match the mesh.
TEST(Repair, RandomSoupsAlwaysGiveConsistentMeshes) {
  std::mt19937 rng(12345);
  size_t with_nonmanifold = 0, with_bowtie = 0, with_flips = 0, with_conflicts = 0, edges = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    PolygonSoup s;
    const int nv = 3 + int(rng() % 6);
    for (int i = 0; i < nv; ++i) s.positions.push_back({double(rng() % 5), double(rng() % 5), 0.0});
    const int nf = int(rng() % 14);
    std::vector<uint32_t> pool(nv);
    for (int f = 0; f < nf; ++f) {
      std::vector<uint32_t> vs;
      if (rng() % 8 == 0) {  // garbage: repeats, out of range, too short
        const int k = int(rng() % 6);
        for (int i = 0; i < k; ++i) vs.push_back(uint32_t(rng() % (nv + 2)));
      } else {  // a proper polygon on distinct vertices
        std::iota(pool.begin(), pool.end(), 0u);
        std::shuffle(pool.begin(), pool.end(), rng);
        vs.assign(pool.begin(), pool.begin() + std::min(nv, 3 + int(rng() % 3)));
      }
      s.add_facet(vs.data(), vs.size());
    }
    if (iter % 97 == 0 && !s.facet_start.empty()) s.facet_start.back() += 3;  // corrupt
    if (iter % 5 == 0) s.edge_tags.push_back({uint32_t(rng() % 10), uint32_t(rng() % 10), 1.0f});
    Mesh m;
    const BuildReport r = build_mesh(s, m, BuildOptions{iter % 2 == 0});
    const auto errs = check_mesh(m);
    ASSERT_TRUE(errs.empty()) << "iteration " << iter << ": " << errs.front();
    EXPECT_EQ(r.vertices, m.vertex_count());
    EXPECT_EQ(r.edges, m.edge_count());
    EXPECT_EQ(r.facets + r.holes, m.face_count());
    EXPECT_EQ(r.face_facet.size(), m.face_count());
    const Topology t = topology(m);
    for (const ComponentInfo& c : t.components) EXPECT_EQ(c.euler() % 2, 0) << "iteration " << iter;
    // Facets read back from the mesh are never degenerate; a soup that needed no
    // repair rebuilds to exactly the same mesh. (A repaired mesh may keep two edge
    // records between the same two vertices, the slit of a detached facet, which a
    // soup cannot tell apart from a non-manifold edge.)
    Mesh again;
    PolygonSoup clean = mesh_to_soup(m);
    clean.edge_tags.clear();
    const BuildReport r2 = build_mesh(clean, again);
    EXPECT_TRUE(r2.degenerate_facets.empty() && r2.invalid_facets.empty()) << "iteration " << iter;
    ASSERT_TRUE(check_mesh(again).empty()) << "iteration " << iter;
    if (r.ok()) {
      EXPECT_TRUE(r2.ok()) << "iteration " << iter << ": " << r2.summary();
      EXPECT_EQ(again.edge_count(), m.edge_count());
      EXPECT_EQ(again.face_count(), m.face_count());
      EXPECT_EQ(r2.boundary_edges, r.boundary_edges);
    }
    with_nonmanifold += !r.nonmanifold_edges.empty();
    with_bowtie += !r.vertex_source.empty();
    with_flips += !r.flipped_facets.empty();
    with_conflicts += !r.orientation_conflicts.empty();
    edges += m.edge_count();
  }
  // The generator really exercised every repair.
  EXPECT_GT(with_nonmanifold, 50u);
  EXPECT_GT(with_bowtie, 50u);
  EXPECT_GT(with_flips, 50u);
  EXPECT_GT(with_conflicts, 50u);
  EXPECT_GT(edges, 10000u);
  std::printf("fuzz: %zu non-manifold, %zu bow-tie, %zu flipped, %zu conflicting, %zu edges\n",
              with_nonmanifold, with_bowtie, with_flips, with_conflicts, edges);
}

}  // namespace
}  // namespace slv::qe
