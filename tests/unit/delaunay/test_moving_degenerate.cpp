// Issue #21's crash classes, at their cause: degenerate point sets that move frame by
// frame (as SLF_TIME moves a terrain's points), through every Delaunay type and every
// accuracy, the way the terrain node drives them (repair by flips, a rebuild when that
// cannot). Every result must be a valid quad-edge mesh; SLF_FLOAT_NAIVE may say its
// predicates contradicted each other but must end with a mesh. Under ASan this read
// outside the mesh (divide and conquer, 7 cocircular naive points) and the naive lifted
// hull of 5 cocircular points made a vertex with two fans.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "algorithms/delaunay/delaunay.h"
#include "quadedge/checks.h"

using namespace slv;

TEST(DelaunayMovingDegenerate, EveryTypeAndAccuracyStaysAMesh) {
  const algo::DelaunayType types[] = {algo::DelaunayType::Incremental, algo::DelaunayType::IncrementalSlow,
                                      algo::DelaunayType::IncrementalNoBound, algo::DelaunayType::DivideAndConquer,
                                      algo::DelaunayType::DivideAndConquerAlternating, algo::DelaunayType::ConvexHull};
  const geom::Accuracy accs[] = {geom::Accuracy::FloatNaive, geom::Accuracy::Float, geom::Accuracy::Exact};
  const char* shapes[] = {"cocircular, rotating", "collinear, sliding", "duplicates, moving"};
  int cases = 0, contradictions = 0;
  for (int shape = 0; shape < 3; ++shape)
    for (int n : {3, 4, 5, 7, 8, 12, 27, 49, 64})
      for (auto type : types)
        for (auto acc : accs) {
          qe::Mesh m;
          for (int frame = 0; frame < 8; ++frame) {
            std::vector<glm::dvec2> p;
            const double t = 0.05 * frame;
            for (int i = 0; i < n; ++i) {
              const double a = 2 * M_PI * i / n + t;
              if (shape == 0) p.emplace_back(std::cos(a), std::sin(a));
              else if (shape == 1) p.emplace_back(i * 0.1 + t, 2.0 * (i * 0.1 + t));
              else p.emplace_back(std::cos(double(i % 3)) + t, std::sin(double(i % 3)));
            }
            if (frame == 0 || !algo::repair_by_flips(m, p, acc)) {
              const algo::DelaunayResult r = algo::delaunay(p, type, acc, frame % 2 == 1, m);
              contradictions += r.inconsistent;
              if (acc != geom::Accuracy::FloatNaive) EXPECT_FALSE(r.inconsistent);
            }
            const std::vector<std::string> problems = qe::check_mesh(m, 3);
            EXPECT_TRUE(problems.empty()) << shapes[shape] << ", " << n << " points, type " << int(type)
                                          << ", accuracy " << int(acc) << ", frame " << frame << ": "
                                          << problems.front();
            ++cases;
          }
        }
  EXPECT_EQ(cases, 3888);
  EXPECT_GT(contradictions, 0);  // the naive cases above do meet contradictions
}

// Points near 1e-301: every naive product underflows to 0, so naive signs call all of
// them collinear where exact signs do not (INCREMENTAL_NO_BOUND then read past its
// points, a heap overflow under ASan). Every type and accuracy ends with a mesh; the
// robust accuracies with the whole triangulation.
TEST(DelaunayMovingDegenerate, TinyCoordinatesEndWithAMesh) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<glm::dvec2> p;
    for (int i = 0; i < 11; ++i) p.emplace_back(u(rng) * 1e-301, u(rng) * 1e-301);
    for (auto acc : {geom::Accuracy::FloatNaive, geom::Accuracy::Float, geom::Accuracy::Exact})
      for (int t = 0; t < 6; ++t) {
        qe::Mesh m;
        const algo::DelaunayResult r = algo::delaunay(p, algo::DelaunayType(t), acc, trial % 2 == 1, m);
        const std::vector<std::string> problems = qe::check_mesh(m, 3);
        EXPECT_TRUE(problems.empty()) << "trial " << trial << " type " << t << ": " << problems.front();
        // Naive signs may give a wrong triangulation here (spec 11.2), said so; the
        // robust accuracies give the whole one.
        if (acc == geom::Accuracy::FloatNaive) continue;
        EXPECT_FALSE(r.inconsistent);
        EXPECT_EQ(r.stats.triangles, 2 * r.stats.distinct_points - r.stats.hull_points - 2)
            << "trial " << trial << " type " << t << " accuracy " << int(acc);
      }
  }
}
