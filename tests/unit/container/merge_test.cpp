// merge_pieces: welding instanced pieces into one consistently oriented mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pieces.h"

namespace slv::algo {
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
  EXPECT_NEAR(r.epsilon, 1e-4 * std::sqrt(3.0), 1e-15);  // default_weld_epsilon: 1e-4 of the diagonal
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

// Spec 11.3: the default weld closes copies rotated from hand-typed constants. A
// wedge of a disc of radius 10 has its second rim vertex at (0.5, 0.866) x 10, typed to
// three digits as SLIDE users do; five copies rotated by exactly 60 degrees each meet
// it 2.5e-4 away (10 x the error of 0.866). With 1e-6 of the diagonal (the old
// default) every seam stays open.
TEST(Merge, DefaultWeldClosesRotatedCopiesOfHandTypedConstants) {
  qe::PolygonSoup wedge;
  wedge.positions = {{0, 0, 0}, {10, 0, 0}, {5, 8.66, 0}};
  wedge.add_facet({0, 1, 2});
  std::vector<MergePiece> pieces;
  for (int k = 0; k < 6; ++k)
    pieces.push_back({&wedge, glm::rotate(glm::dmat4(1.0), k * M_PI / 3, glm::dvec3(0, 0, 1)), "w" + std::to_string(k)});
  qe::Mesh m;
  const MergeResult r = merge_pieces(pieces, 0.0, m);
  EXPECT_EQ(r.welded_vertices, 7u);    // the centre and six rim vertices
  EXPECT_EQ(r.boundary_edges(), 6u);   // the rim only: every seam closed
  EXPECT_EQ(qe::topology(m).genus, 0);
  EXPECT_TRUE(qe::check_mesh(m).empty());
  qe::Mesh old;
  const MergeResult o = merge_pieces(pieces, 1e-6 * 20.0, old);
  EXPECT_EQ(o.welded_vertices, 13u);  // the centre welds; the 12 rim vertices do not
  EXPECT_EQ(o.boundary_edges(), 18u);
}

// ... while vertices a thousandth of a part's size apart stay apart, even when the
// part is small in a large scene (the cap: 4e-4 of the smallest piece's diagonal).
TEST(Merge, DefaultWeldKeepsAThousandthOfAPartApart) {
  qe::PolygonSoup small;  // two triangles of size 1 whose tips are 1e-3 apart
  small.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5 + 1e-3, 1, 0}, {1.5, 0, 0}, {1, 0, 0}};
  small.add_facet({0, 1, 2});
  small.add_facet({5, 4, 3});
  qe::PolygonSoup big = test::square();
  for (const double scene_scale : {1.0, 100.0}) {
    std::vector<MergePiece> pieces = {{&small, glm::dmat4(1.0), "small"}};
    if (scene_scale > 1) pieces.push_back({&big, glm::scale(glm::dmat4(1.0), glm::dvec3(scene_scale)), "big"});
    qe::Mesh m;
    const MergeResult r = merge_pieces(pieces, 0.0, m);
    EXPECT_LT(r.epsilon, 1e-3) << "scene scale " << scene_scale;
    // (1, 0, 0) twice welds; the tips stay two.
    EXPECT_EQ(r.welded_vertices, 5u + (scene_scale > 1 ? 4u : 0u)) << "scene scale " << scene_scale;
  }
  EXPECT_NEAR(default_weld_epsilon(1000.0, 1.0), 4e-4, 1e-18);
  EXPECT_NEAR(default_weld_epsilon(10.0, 100.0), 1e-3, 1e-18);
  EXPECT_EQ(default_weld_epsilon(0.0, 0.0), 0.0);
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
}  // namespace slv::algo

namespace slv::algo {
namespace {

// A closed torus cut into random pieces; each piece is stored in its own frame (the
// inverse of a random rigid motion, sometimes mirrored, its facets then stored
// reversed) and instanced back with that motion. Merging must give the torus again:
// every vertex welded despite rounding, no boundary, nothing flipped, genus 1.
TEST(Merge, RandomlyInstancedPiecesReassembleATorus) {
  const int n = 12, mrings = 8;
  std::vector<glm::dvec3> pos;
  for (int j = 0; j < mrings; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / mrings;
      pos.push_back({(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  auto id = [&](int i, int j) { return uint32_t((j % mrings) * n + (i % n)); };
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int npieces = 1 + int(rng() % 7);
    std::vector<qe::PolygonSoup> soups(npieces);
    std::vector<glm::dmat4> motion(npieces);
    std::vector<bool> mirrored(npieces);
    for (int p = 0; p < npieces; ++p) {
      glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(5 * U(rng), 5 * U(rng), 5 * U(rng)));
      m = glm::rotate(m, M_PI * U(rng), glm::normalize(glm::dvec3(U(rng), U(rng), U(rng)) + glm::dvec3(0, 0, 1e-3)));
      mirrored[p] = rng() % 3 == 0;
      if (mirrored[p]) m = glm::scale(m, glm::dvec3(1, -1, 1));
      motion[p] = m;
    }
    for (int j = 0; j < mrings; ++j)
      for (int i = 0; i < n; ++i) {
        const int p = int(rng() % npieces);
        qe::PolygonSoup& s = soups[p];
        const glm::dmat4 inv = glm::inverse(motion[p]);
        uint32_t q[4] = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
        uint32_t local[4];
        for (int k = 0; k < 4; ++k) {
          local[k] = uint32_t(s.positions.size());
          s.positions.push_back(glm::dvec3(inv * glm::dvec4(pos[q[k]], 1.0)));  // unshared corners
        }
        if (mirrored[p]) std::reverse(local, local + 4);
        s.add_facet(local, 4);
      }
    std::vector<MergePiece> pieces;
    for (int p = 0; p < npieces; ++p) pieces.push_back({&soups[p], motion[p], "piece" + std::to_string(p)});
    qe::Mesh m;
    const MergeResult r = merge_pieces(pieces, 0.0, m);
    ASSERT_EQ(r.welded_vertices, size_t(n * mrings)) << "trial " << trial;
    EXPECT_TRUE(r.build.ok()) << "trial " << trial << ": " << r.summary();
    EXPECT_EQ(r.boundary_edges(), 0u);
    const qe::Topology t = qe::topology(m);
    EXPECT_EQ(t.edges, size_t(2 * n * mrings));
    EXPECT_EQ(t.facets, size_t(n * mrings));
    EXPECT_EQ(t.genus, 1);
    EXPECT_GT(test::signed_volume(m), 0.0) << "trial " << trial;  // outward, as the torus was built
  }
}

}  // namespace
}  // namespace slv::algo
