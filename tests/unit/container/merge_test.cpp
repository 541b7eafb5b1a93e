// merge_pieces: welding instanced pieces into one consistently oriented mesh.
#include <gtest/gtest.h>

#include "pieces.h"

namespace slv::nodes {
namespace {

TEST(Merge, SixSquaresMakeACube) {
  const qe::PolygonSoup sq = test::square();
  qe::Mesh m;
  const MergeResult r = merge_pieces(test::cube_pieces(sq), 0.0, m);
  EXPECT_TRUE(r.build.ok()) << r.summary();
  EXPECT_EQ(r.input_vertices, 24u);
  EXPECT_EQ(r.welded_vertices, 8u);
  EXPECT_EQ(r.boundary_edges(), 0u);
  EXPECT_EQ(r.summary(), "");
  EXPECT_TRUE(qe::check_mesh(m).empty());
  const qe::Topology t = qe::topology(m);
  EXPECT_EQ(t.vertices, 8u);
  EXPECT_EQ(t.edges, 12u);
  EXPECT_EQ(t.facets, 6u);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.components.size(), 1u);
  EXPECT_NEAR(test::signed_volume(m), 1.0, 1e-12);
  EXPECT_NEAR(r.epsilon, 1e-6 * std::sqrt(3.0), 1e-15);
  for (qe::Index v = 0; v < 8; ++v) EXPECT_EQ(qe::valence(m, v), 3u);
}

TEST(Merge, MissingSideLeavesFourBoundaryEdges) {
  const qe::PolygonSoup sq = test::square();
  qe::Mesh m;
  const MergeResult r = merge_pieces(test::cube_pieces(sq, /*leave_out=*/0), 0.0, m);
  EXPECT_EQ(r.boundary_edges(), 4u);
  EXPECT_EQ(r.build.holes, 1u);
  // The four sides around the missing top each contribute one boundary edge.
  ASSERT_EQ(r.boundary.size(), 4u);
  for (const BoundarySource& b : r.boundary) {
    EXPECT_EQ(b.edges, 1u) << b.origin;
    EXPECT_EQ(b.facets, std::vector<uint32_t>{0});
    EXPECT_NE(b.origin, "square#0");
  }
  EXPECT_EQ(r.summary().rfind("4 boundary edges: square#2 facet 0; square#3 facet 0; square#4 facet 0; square#5 facet 0", 0), 0u) << r.summary();
  const qe::Topology t = qe::topology(m);
  EXPECT_EQ(t.vertices, 8u);
  EXPECT_EQ(t.edges, 12u);
  EXPECT_EQ(t.facets, 5u);
  EXPECT_EQ(t.boundary_edges, 4u);
}

TEST(Merge, MirroredInstanceIsReversedSoOrientationStaysConsistent) {
  const qe::PolygonSoup sq = test::square();
  auto pieces = test::cube_pieces(sq);
  // The top square mirrored in x: the same square, but its vertex order now faces down.
  pieces[0].transform = glm::scale(pieces[0].transform, glm::dvec3(-1, 1, 1));
  qe::Mesh m;
  const MergeResult r = merge_pieces(pieces, 0.0, m);
  EXPECT_TRUE(r.build.flipped_facets.empty()) << r.summary();
  EXPECT_EQ(r.boundary_edges(), 0u);
  EXPECT_EQ(m.edge_count(), 12u);
  EXPECT_NEAR(test::signed_volume(m), 1.0, 1e-12);
  EXPECT_TRUE(qe::check_mesh(m).empty());
}

TEST(Merge, SharpEdgesAndCornersSurviveWelding) {
  qe::PolygonSoup sharp = test::square();
  sharp.edge_tags = {{0, 1, 1.0f}, {1, 2, 1.0f}, {2, 3, 1.0f}, {3, 0, 1.0f}};
  sharp.vertex_corner = {1, 0, 0, 0};
  const qe::PolygonSoup plain = test::square();
  auto pieces = test::cube_pieces(plain);
  pieces[0].soup = &sharp;  // only the top square carries tags
  qe::Mesh m;
  const MergeResult r = merge_pieces(pieces, 0.0, m);
  EXPECT_TRUE(r.build.ok()) << r.summary();
  size_t sharp_edges = 0;
  qe::for_each_live_edge(m, [&](qe::Index ed) {
    if (m.edge_sharpness[ed] == 1.0f) {
      ++sharp_edges;
      EXPECT_NEAR(m.position[m.org(qe::primal(ed))].z, 0.5, 1e-12);
      EXPECT_NEAR(m.position[m.dest(qe::primal(ed))].z, 0.5, 1e-12);
    }
  });
  EXPECT_EQ(sharp_edges, 4u);
  size_t corners = 0;
  for (qe::Index v = 0; v < m.vertex_count(); ++v) corners += m.vertex_corner[v];
  EXPECT_EQ(corners, 1u);
}

TEST(Merge, EpsilonDecidesWhatWelds) {
  qe::PolygonSoup jitter = test::square();
  jitter.positions[2] += glm::dvec3(1e-9, -1e-9, 0);
  const qe::PolygonSoup sq = test::square();
  auto pieces = test::cube_pieces(sq);
  pieces[0].soup = &jitter;
  qe::Mesh m;
  EXPECT_EQ(merge_pieces(pieces, 0.0, m).welded_vertices, 8u);  // 1e-9 < 1.7e-6
  const MergeResult tight = merge_pieces(pieces, 1e-12, m);
  EXPECT_EQ(tight.welded_vertices, 9u);  // the jittered corner stays apart
  EXPECT_EQ(tight.boundary_edges(), 4u);
}

TEST(Merge, PositionOnlyUpdate) {
  const qe::PolygonSoup sq = test::square();
  auto pieces = test::cube_pieces(sq);
  qe::Mesh m;
  MergeResult r = merge_pieces(pieces, 0.0, m);
  for (MergePiece& p : pieces) p.transform = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0)) * p.transform;
  const size_t edges = m.edge_count();
  update_merged_positions(pieces, r, m);
  EXPECT_EQ(m.edge_count(), edges);
  EXPECT_NEAR(test::signed_volume(m), 8.0, 1e-12);
  EXPECT_TRUE(qe::check_mesh(m).empty());
}

TEST(Merge, EmptyAndNullPieces) {
  qe::Mesh m;
  MergeResult r = merge_pieces({}, 0.0, m);
  EXPECT_EQ(m.vertex_count(), 0u);
  EXPECT_EQ(r.epsilon, 0.0);
  const qe::PolygonSoup sq = test::square();
  r = merge_pieces({{nullptr, glm::dmat4(1.0), "nothing"}, {&sq, glm::dmat4(1.0), "one"}}, 0.0, m);
  EXPECT_EQ(m.facet_count(), 1u);
  EXPECT_EQ(r.boundary.size(), 1u);
  EXPECT_EQ(r.boundary[0].origin, "one");
  // A degenerate piece (all points equal): welded to one vertex, facet dropped, no crash.
  qe::PolygonSoup dot = test::square();
  for (auto& p : dot.positions) p = glm::dvec3(1, 2, 3);
  r = merge_pieces({{&dot, glm::dmat4(1.0), "dot"}}, 0.0, m);
  EXPECT_EQ(r.welded_vertices, 1u);
  EXPECT_EQ(r.build.degenerate_facets.size(), 1u);
  EXPECT_TRUE(qe::check_mesh(m).empty());
}

TEST(Merge, ManyPiecesWeldInLinearTime) {
  // A 60 x 60 grid of separate unit quads (14400 corners) must weld to 61 x 61.
  qe::PolygonSoup unit;
  unit.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  unit.add_facet({0, 1, 2, 3});
  std::vector<MergePiece> pieces;
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 60; ++i) pieces.push_back({&unit, glm::translate(glm::dmat4(1.0), glm::dvec3(i, j, 0)), ""});
  qe::Mesh m;
  const MergeResult r = merge_pieces(pieces, 0.0, m);
  EXPECT_EQ(r.welded_vertices, 61u * 61u);
  EXPECT_EQ(r.boundary_edges(), 240u);
  EXPECT_EQ(m.edge_count(), 2u * 60u * 61u);
}

}  // namespace
}  // namespace slv::nodes
