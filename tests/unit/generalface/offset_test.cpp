// Offset contours from the cached Voronoi diagram: exact distance, inside, topology
// (loops split and vanish at the medial axis), convex parallel polygons, re-tracing.
#include <gtest/gtest.h>

#include "gf_test_util.h"

using namespace gft;
using slv::algo::offset_contours;
using slv::algo::OffsetContour;
using slv::algo::segment_voronoi;

namespace {

bool segments_cross(dvec2 a, dvec2 b, dvec2 c, dvec2 d) {
  using slv::geom::orient2d;
  return orient2d(a, b, c) * orient2d(a, b, d) < 0 && orient2d(c, d, a) * orient2d(c, d, b) < 0;
}

// Distance to the diagram's sites: the contours as snapped to its grid.
double site_distance(const slv::algo::SegmentVoronoi& vd, dvec2 p) {
  double best = 1e300;
  for (const auto& s : vd.sites) if (s.is_segment) best = std::min(best, slv::algo::site_distance(s, p));
  return best;
}

void check_offsets(const GeneralFaceInput& in, const slv::algo::SegmentVoronoi& vd,
                   const std::vector<OffsetContour>& loops, double d, double tol) {
  for (const auto& l : loops) {
    ASSERT_GE(l.points.size(), 3u);
    for (size_t i = 0; i < l.points.size(); ++i) {
      const dvec2 p = l.points[i], q = l.points[(i + 1) % l.points.size()];
      EXPECT_NEAR(site_distance(vd, p), d, 1e-12 * (1 + d)) << p.x << " " << p.y;
      // The input contours differ from the snapped sites by at most a grid step.
      EXPECT_NEAR(contour_distance(in, p), d, vd.quantum);
      EXPECT_TRUE(inside_face(in, p));
      // Between samples the curve stays within the chord tolerance of distance d.
      const double mid = site_distance(vd, 0.5 * (p + q));
      EXPECT_GE(mid, d - tol - 1e-12);
      EXPECT_LE(mid, d + 1e-12);
    }
  }
  // No loop crosses itself or another.
  std::vector<std::pair<dvec2, dvec2>> segs;
  for (const auto& l : loops)
    for (size_t i = 0; i < l.points.size(); ++i) segs.push_back({l.points[i], l.points[(i + 1) % l.points.size()]});
  for (size_t i = 0; i < segs.size(); ++i)
    for (size_t j = i + 1; j < segs.size(); ++j)
      EXPECT_FALSE(segments_cross(segs[i].first, segs[i].second, segs[j].first, segs[j].second));
}

// Traces and requires that every chain of pieces closed (no warning).
std::vector<OffsetContour> trace(const slv::algo::SegmentVoronoi& vd, double d, double tol) {
  std::string w;
  auto loops = offset_contours(vd, d, tol, &w);
  EXPECT_TRUE(w.empty()) << "d = " << d << ": " << w;
  return loops;
}

}  // namespace

TEST(GeneralFaceOffsets, SquareGivesTheInnerSquare) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const auto vd = segment_voronoi(in, 1e-3);
  const auto loops = trace(vd, 0.5, 1e-3);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].points.size(), 4u);
  EXPECT_FALSE(loops[0].around_hole);
  for (const dvec2 c : {dvec2(0.5, 0.5), dvec2(1.5, 0.5), dvec2(1.5, 1.5), dvec2(0.5, 1.5)}) {
    double best = 1e9;
    for (auto& p : loops[0].points) best = std::min(best, glm::length(p - c));
    EXPECT_LT(best, 1e-12);
  }
  EXPECT_TRUE(trace(vd, 1.0000001, 1e-3).empty());  // past the centre
}

TEST(GeneralFaceOffsets, ConvexPolygonOffsetIsItsInwardParallelPolygon) {
  std::mt19937 rng(7);
  const int n = 12;
  GeneralFaceInput in;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * M_PI * (i + 0.3 * std::uniform_real_distribution<double>(-1, 1)(rng)) / n;
    in.outer.emplace_back(4 * std::cos(th), 4 * std::sin(th), 0);
  }
  const double d = 0.05;
  // Expected: intersect the lines of consecutive edges moved inwards by d.
  std::vector<dvec2> expect;
  for (int i = 0; i < n; ++i) {
    const dvec2 a(in.outer[(i + n - 1) % n]), b(in.outer[i]), c(in.outer[(i + 1) % n]);
    auto shifted = [&](dvec2 p, dvec2 q) {
      const dvec2 t = glm::normalize(q - p);
      return std::pair<dvec2, dvec2>{p + d * dvec2(-t.y, t.x), t};
    };
    auto [p1, t1] = shifted(a, b);
    auto [p2, t2] = shifted(b, c);
    const double s = ((p2.x - p1.x) * t2.y - (p2.y - p1.y) * t2.x) / (t1.x * t2.y - t1.y * t2.x);
    expect.push_back(p1 + s * t1);
  }
  const auto vd = segment_voronoi(in, 1e-4);
  const auto loops = trace(vd, d, 1e-4);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].points.size(), size_t(n));
  for (auto& e : expect) {
    double best = 1e9;
    for (auto& p : loops[0].points) best = std::min(best, glm::length(p - e));
    EXPECT_LT(best, 1e-8);
  }
  check_offsets(in, vd, loops, d, 1e-4);
}

TEST(GeneralFaceOffsets, DumbbellSplitsIntoTwoThenVanishes) {
  // Two 2x2 squares joined by a corridor of width 0.5 (half-width 0.25).
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {2, 0}, {2, 0.75}, {4, 0.75}, {4, 0}, {6, 0}, {6, 2}, {4, 2},
                   {4, 1.25}, {2, 1.25}, {2, 2}, {0, 2}});
  const auto vd = segment_voronoi(in, 1e-4);
  for (double d : {0.1, 0.2, 0.24}) {
    const auto loops = trace(vd, d, 1e-4);
    EXPECT_EQ(loops.size(), 1u) << d;
    check_offsets(in, vd, loops, d, 1e-4);
  }
  for (double d : {0.26, 0.5, 0.9}) {
    const auto loops = trace(vd, d, 1e-4);
    EXPECT_EQ(loops.size(), 2u) << d;
    check_offsets(in, vd, loops, d, 1e-4);
  }
  EXPECT_EQ(trace(vd, 1.01, 1e-4).size(), 0u);
}

TEST(GeneralFaceOffsets, AnnulusLoopsAroundTheHoleHaveArcs) {
  const GeneralFaceInput in = annulus();
  const double tol = 1e-4;
  const auto vd = segment_voronoi(in, tol);
  const auto loops = trace(vd, 0.2, tol);
  ASSERT_EQ(loops.size(), 2u);
  check_offsets(in, vd, loops, 0.2, tol);
  const OffsetContour& hole = loops[0].around_hole ? loops[0] : loops[1];
  const OffsetContour& outer = loops[0].around_hole ? loops[1] : loops[0];
  EXPECT_TRUE(hole.around_hole);
  EXPECT_FALSE(outer.around_hole);
  // Four reflex corners of the hole: arcs sampled into many points.
  EXPECT_GT(hole.points.size(), 4u + 4u * 3u);
  // The hole loop lies inside the outer loop (nested).
  std::vector<dvec3> o;
  for (auto& p : outer.points) o.emplace_back(p, 0);
  for (auto& p : hole.points) EXPECT_TRUE(inside_loop(o, p));
  // Larger distances: the narrow parts close up, loops merge and vanish.
  for (double d : {0.35, 0.45, 0.5, 0.6}) check_offsets(in, vd, trace(vd, d, tol), d, tol);
  EXPECT_TRUE(trace(vd, 3.0, tol).empty());
}

TEST(GeneralFaceOffsets, RandomFacesManyDistances) {
  const GeneralFaceInput in = random_face(4, 50, 2, 8);
  const double tol = 1e-3;
  const auto vd = segment_voronoi(in, tol);
  for (double d = 0.05; d < 4; d += 0.37) check_offsets(in, vd, trace(vd, d, tol), d, tol);
  // Small d: one loop near the outer contour and one around each hole.
  const auto loops = trace(vd, 0.01, tol);
  EXPECT_EQ(loops.size(), 1u + in.contours.size());
  size_t holes = 0;
  for (auto& l : loops) holes += l.around_hole;
  EXPECT_EQ(holes, in.contours.size());
}

TEST(GeneralFaceOffsets, RetraceCountsAndNonPositiveDistances) {
  const auto vd = segment_voronoi(annulus(), 1e-3);
  slv::algo::OffsetStats st;
  std::string w;
  for (double d : slv::algo::offset_distances(4, 0.1, 0.4)) offset_contours(vd, d, 1e-3, &w, &st);
  EXPECT_EQ(st.traces, 4u);
  EXPECT_TRUE(w.empty());
  EXPECT_TRUE(offset_contours(vd, -0.1, 1e-3, &w, &st).empty());
  EXPECT_NE(w.find("negative"), std::string::npos);
  EXPECT_TRUE(offset_contours(vd, 0.0, 1e-3, &w, &st).empty());
  EXPECT_EQ(st.traces, 6u);
}

TEST(GeneralFaceOffsets, OffsetDistancesFollowTheSeedFields) {
  using slv::algo::offset_distances;
  EXPECT_TRUE(offset_distances(0, 0.1, 0.5).empty());
  EXPECT_EQ(offset_distances(1, 0.1, 0.5), std::vector<double>{0.1});
  const auto d = offset_distances(5, 0.1, 0.5);
  ASSERT_EQ(d.size(), 5u);
  EXPECT_DOUBLE_EQ(d[0], 0.1);
  EXPECT_DOUBLE_EQ(d[2], 0.3);
  EXPECT_DOUBLE_EQ(d[4], 0.5);
}

TEST(GeneralFaceOffsets, CacheRetracesWithoutRebuildingTheDiagram) {
  slv::algo::OffsetCache cache;
  GeneralFaceInput in = annulus();
  cache.diagram(in, 1e-3);
  auto sets = cache.offsets(3, 0.1, 0.3, 1e-3);
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[0].size(), 2u);  // d = 0.1: around the hole and inside the outer contour
  // Only the offset fields change: the diagram is reused.
  cache.diagram(in, 1e-3);
  sets = cache.offsets(5, 0.05, 0.5, 1e-3);
  EXPECT_EQ(sets.size(), 5u);
  EXPECT_EQ(cache.diagram_builds(), 1u);
  EXPECT_EQ(cache.trace_stats().traces, 8u);
  // A moved point, or another tolerance, rebuilds it.
  in.contours[0][0].x += 0.01;
  cache.diagram(in, 1e-3);
  EXPECT_EQ(cache.diagram_builds(), 2u);
  cache.diagram(in, 1e-4);
  EXPECT_EQ(cache.diagram_builds(), 3u);
  EXPECT_EQ(cache.offsets(0, 0, 0, 1e-3).size(), 0u);
}

TEST(GeneralFaceOffsets, ManyRandomFacesAllChainsClose) {
  for (unsigned seed = 20; seed < 28; ++seed) {
    const GeneralFaceInput in = random_face(seed, 24 + 4 * (seed % 5), 1 + seed % 2, 5 + seed % 4);
    const double tol = 1e-3;
    const auto vd = segment_voronoi(in, tol);
    ASSERT_TRUE(vd.errors.empty());
    for (double d = 0.03; d < 5; d *= 1.7) check_offsets(in, vd, trace(vd, d, tol), d, tol);
  }
}

TEST(GeneralFaceOffsets, DegenerateIntegerPolygonsTraceClosedLoops) {
  // Random integer polygons: parallel edges, cocircular and collinear points, Voronoi
  // vertices of high degree. Every chain must still close at every distance.
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> coord(-6, 6), len(4, 10);
  size_t traced = 0;
  for (int trial = 0; trial < 200; ++trial) {
    GeneralFaceInput in;
    const int n = len(rng);
    for (int i = 0; i < n; ++i) in.outer.emplace_back(coord(rng), coord(rng), 0);
    const auto vd = segment_voronoi(in, 1e-3);
    if (!vd.errors.empty()) continue;
    GeneralFaceInput clean;  // the contour as the diagram sees it (after repairs)
    for (const auto& s : vd.sites) if (s.is_segment) clean.outer.emplace_back(s.a, 0);
    for (double d : {0.25, 0.5, 1.0, 1.5, 2.5}) {
      check_offsets(clean, vd, trace(vd, d, 1e-3), d, 1e-3);
      ++traced;
    }
  }
  EXPECT_GT(traced, 50u);
}
