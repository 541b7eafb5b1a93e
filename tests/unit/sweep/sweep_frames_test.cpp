// Sweep frames: the double-reflection RMF against the helix's analytic rotation-
// minimising frame, the twist between consecutive frames, Frenet-like frames and their
// fallback where the curvature vanishes, degenerate paths.
#include <gtest/gtest.h>

#include <cstdio>

#include "sweep_test_util.h"

namespace {

using namespace slv;
using glm::dvec3;
using test::kPi;

void expect_orthonormal(const algo::SweepFrames& f, double tol = 1e-12) {
  for (const algo::SweepFrame& fr : f.frames) {
    EXPECT_NEAR(glm::length(fr.t), 1, tol);
    EXPECT_NEAR(glm::length(fr.n), 1, tol);
    EXPECT_NEAR(glm::dot(fr.t, fr.n), 0, tol);
    EXPECT_LT(glm::length(glm::cross(fr.n, fr.b) - fr.t), tol);
  }
}

// The helix (a cos u, a sin u, b u): Frenet N = (-cos u, -sin u, 0), B = T x N =
// (b sin u, -b cos u, a) / c, c = sqrt(a^2 + b^2), torsion tau = b / c^2. A rotation-
// minimising normal turns against the Frenet frame at d(theta)/ds = -tau, so at
// parameter u (arc length c u) theta(u) = theta(0) - b u / c.
double max_helix_rmf_error(size_t n, bool exact_tangents, bool uneven) {
  const double turns = 2, a = 1, b = 0.3, c = std::sqrt(a * a + b * b);
  const test::Path h = test::helix(n, turns, a, b, uneven);
  const std::vector<dvec3> none;
  const algo::SweepFrames f = algo::sweep_frames(h.p, exact_tangents ? h.t : none, false, true);
  expect_orthonormal(f, 1e-10);
  double theta0 = 0, err = 0;
  for (size_t i = 0; i < n; ++i) {
    const double u = test::helix_u(i, n, turns, uneven);
    const dvec3 N{-std::cos(u), -std::sin(u), 0}, B = dvec3{b * std::sin(u), -b * std::cos(u), a} / c;
    const double theta = std::atan2(glm::dot(f.frames[i].n, B), glm::dot(f.frames[i].n, N));
    if (i == 0) theta0 = theta;
    err = std::max(err, std::abs(std::remainder(theta - (theta0 - b * u / c), 2 * kPi)));
  }
  return err;
}

TEST(SweepFrames, HelixRmfMatchesAnalyticRate) {
  // Evenly sampled, every step of the double reflection is the same screw motion and
  // the result is exact to rounding; unevenly sampled it converges at O(h^4).
  const double e_exact = max_helix_rmf_error(4000, true, false);
  const double e_est = max_helix_rmf_error(20000, false, false);
  const double u_exact = max_helix_rmf_error(4000, true, true);
  const double u_est = max_helix_rmf_error(20000, false, true);
  const double u_coarse = max_helix_rmf_error(1000, true, true);
  std::printf("helix RMF angle error, even / uneven samples: exact tangents (4000) %.3g / %.3g, "
              "estimated (20000) %.3g / %.3g; uneven, 1000 samples %.3g\n",
              e_exact, u_exact, e_est, u_est, u_coarse);
  EXPECT_LT(e_exact, 1e-6);
  EXPECT_LT(e_est, 1e-6);
  EXPECT_LT(u_exact, 1e-6);
  EXPECT_LT(u_est, 1e-6);
  EXPECT_GT(u_coarse, 20 * u_exact);  // 4x the spacing: about 4^4 = 256x the error
}

// The rotation of frame i+1 about t_{i+1} against frame i carried by the smallest
// rotation taking t_i to t_{i+1}: the twist one step adds.
double step_twist(const algo::SweepFrame& f0, const algo::SweepFrame& f1) {
  const dvec3 k = glm::cross(f0.t, f1.t);
  const double s = glm::length(k), c = glm::dot(f0.t, f1.t);
  dvec3 v = f0.n;
  if (s > 0) {
    const dvec3 kh = k / s;
    v = v * c + glm::cross(kh, v) * s + kh * glm::dot(kh, v) * (1 - c);
  }
  return std::atan2(glm::dot(glm::cross(v, f1.n), f1.t), glm::dot(v, f1.n));
}

TEST(SweepFrames, ConsecutiveTwistBounded) {
  const test::Path h = test::helix(400, 2);
  const algo::SweepFrames rmf = algo::sweep_frames(h.p, {}, false, true);
  const algo::SweepFrames fr = algo::sweep_frames(h.p, {}, false, false);
  double rmf_max = 0, frenet_min = 1e9;
  for (size_t i = 0; i + 1 < h.p.size(); ++i) {
    rmf_max = std::max(rmf_max, std::abs(step_twist(rmf.frames[i], rmf.frames[i + 1])));
    frenet_min = std::min(frenet_min, std::abs(step_twist(fr.frames[i], fr.frames[i + 1])));
  }
  std::printf("per-step twist: RMF max %.3g rad, Frenet min %.3g rad (tau ds = %.3g)\n", rmf_max, frenet_min,
              0.3 / std::sqrt(1.09) * 4 * kPi / 399);
  // Frenet turns by tau * ds each step; the RMF by a vanishing amount (O(ds^3)).
  EXPECT_LT(rmf_max, 1e-5);
  EXPECT_GT(frenet_min, 1e-3);

  const test::Path k = test::trefoil(600);
  const algo::SweepFrames kr = algo::sweep_frames(k.p, {}, true, true);
  expect_orthonormal(kr);
  double knot_max = 0;
  for (size_t i = 0; i + 1 < k.p.size(); ++i)
    knot_max = std::max(knot_max, std::abs(step_twist(kr.frames[i], kr.frames[i + 1])));
  EXPECT_LT(knot_max, 1e-4);
}

TEST(SweepFrames, FrenetOnHelixIsAnalytic) {
  const test::Path h = test::helix(500, 2);
  const algo::SweepFrames f = algo::sweep_frames(h.p, h.t, false, false);
  expect_orthonormal(f);
  // Interior samples: exact (the neighbours' tangents are symmetric); the ends use a
  // one-sided estimate, second order in the sample spacing (0.025 here).
  for (size_t i = 0; i < h.p.size(); ++i) {
    const double u = 4 * kPi * double(i) / 499;
    const double tol = (i == 0 || i == 499) ? 1e-3 : 1e-9;
    EXPECT_LT(glm::length(f.frames[i].n - dvec3{-std::cos(u), -std::sin(u), 0}), tol) << i;
  }
}

TEST(SweepFrames, FrenetFallbackOnStraightStretches) {
  // A straight line: no curvature anywhere; n is the least aligned axis, constant.
  std::vector<dvec3> line;
  for (int i = 0; i < 10; ++i) line.push_back({double(i), 0, 0});
  for (bool rmf : {false, true}) {
    const algo::SweepFrames f = algo::sweep_frames(line, {}, false, rmf);
    expect_orthonormal(f);
    for (const auto& fr : f.frames) {
      EXPECT_LT(glm::length(fr.t - dvec3{1, 0, 0}), 1e-15);
      EXPECT_LT(glm::length(fr.n - dvec3{0, 1, 0}), 1e-15);
      EXPECT_LT(glm::length(fr.b - dvec3{0, 0, 1}), 1e-15);
    }
  }
  // A straight run between two bends in different planes: the straight samples carry
  // the last Frenet frame (no NaN, no jump), and the first samples take the first bend's.
  std::vector<dvec3> p;
  for (int i = 0; i <= 10; ++i) p.push_back({double(i), 0, 0});
  for (int i = 1; i <= 10; ++i) {
    const double a = kPi / 2 * i / 10;
    p.push_back({10 + std::sin(a), 0, 1 - std::cos(a)});  // bends up, in the xz plane
  }
  const algo::SweepFrames f = algo::sweep_frames(p, {}, false, false);
  expect_orthonormal(f);
  for (int i = 0; i < 9; ++i) EXPECT_LT(glm::length(f.frames[i].n - f.frames[0].n), 1e-12) << i;
  EXPECT_LT(glm::length(f.frames[0].n - dvec3{0, 0, 1}), 1e-9);  // towards the bend
}

TEST(SweepFrames, ClosedPathHolonomy) {
  // A planar circle: the RMF comes back to itself.
  const test::Path c = test::ring(100);
  const algo::SweepFrames fc = algo::sweep_frames(c.p, {}, true, true);
  EXPECT_NEAR(fc.closing_angle, 0, 1e-9);
  // A trefoil: it does not (and the angle is a proper angle).
  const test::Path k = test::trefoil(400);
  const algo::SweepFrames fk = algo::sweep_frames(k.p, k.t, true, true);
  EXPECT_GT(std::abs(fk.closing_angle), 1.0);
  EXPECT_LE(std::abs(fk.closing_angle), 180.0);
  // The length includes the closing segment.
  EXPECT_NEAR(fc.length, 100 * 2 * std::sin(kPi / 100), 1e-12);
}

TEST(SweepFrames, DegeneratePaths) {
  // Repeated samples: the same frame, a warning, no NaN.
  std::vector<dvec3> p = test::helix(20).p;
  p.insert(p.begin() + 5, p[5]);
  p.insert(p.begin() + 5, p[5]);
  p.insert(p.begin(), p[0]);
  p.push_back(p.back());
  for (bool rmf : {false, true}) {
    const algo::SweepFrames f = algo::sweep_frames(p, {}, false, rmf);
    EXPECT_EQ(f.repeated_samples, 4u);
    EXPECT_TRUE(test::has_message(f.warnings, "repeated path samples"));
    expect_orthonormal(f);
    EXPECT_LT(glm::length(f.frames[7].n - f.frames[6].n), 1e-15);
    EXPECT_LT(glm::length(f.frames[0].n - f.frames[1].n), 1e-15);
  }
  // Every sample at one point.
  const std::vector<dvec3> same(5, dvec3{1, 2, 3});
  const algo::SweepFrames z = algo::sweep_frames(same, {}, true, true);
  EXPECT_TRUE(test::has_message(z.warnings, "zero length"));
  expect_orthonormal(z);
  // A path that turns back on itself (a cusp).
  const std::vector<dvec3> back = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  const algo::SweepFrames cb = algo::sweep_frames(back, {}, false, true);
  EXPECT_TRUE(test::has_message(cb.warnings, "cusp"));
  expect_orthonormal(cb);
  // Zero given tangents: the estimate is used there.
  const test::Path h = test::helix(30);
  std::vector<dvec3> t = h.t;
  t[7] = dvec3(0);
  const algo::SweepFrames g = algo::sweep_frames(h.p, t, false, true);
  EXPECT_TRUE(test::has_message(g.warnings, "tangents are zero"));
  expect_orthonormal(g);
}

}  // namespace
