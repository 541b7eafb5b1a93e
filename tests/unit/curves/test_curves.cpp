// Curve evaluation against closed forms: B-splines reproduce polynomials of degree <
// order exactly when their controls are the polynomial's blossom values (on any knots),
// Bezier curves equal their Bernstein sums, clamped knots interpolate the end controls,
// closed curves close with C^(order-2) continuity, and the samples are those documented
// in curves.h (slices segments over the whole curve, evenly in its parameter).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "algorithms/curves/curves.h"

using namespace slv::algo;
using glm::dvec3;

namespace {

// A cubic in each coordinate: x = 1 + 2t - t^2 + 0.5 t^3, y = 3 - t + 0.25 t^2 - 0.1 t^3,
// z = -2 + 0.5 t + t^2 + 0.2 t^3, truncated to degree `deg`.
const double kCoef[3][4] = {{1, 2, -1, 0.5}, {3, -1, 0.25, -0.1}, {-2, 0.5, 1, 0.2}};

dvec3 poly(double t, int deg) {
  dvec3 p(0.0);
  for (int c = 0; c < 3; ++c)
    for (int m = 0; m <= deg; ++m) p[c] += kCoef[c][m] * std::pow(t, m);
  return p;
}

// Elementary symmetric polynomial e_m of the values.
double elementary(const std::vector<double>& v, int m) {
  std::vector<double> e(static_cast<size_t>(m) + 1, 0.0);
  e[0] = 1.0;
  for (double x : v)
    for (int j = m; j >= 1; --j) e[static_cast<size_t>(j)] += x * e[static_cast<size_t>(j) - 1];
  return e[static_cast<size_t>(m)];
}
double binom(int n, int k) {
  double c = 1;
  for (int j = 1; j <= k; ++j) c = c * (n - k + j) / j;
  return c;
}
// The blossom of poly(., deg) in p = order-1 arguments: t^m -> e_m / C(p, m).
dvec3 blossom(const std::vector<double>& args, int deg) {
  const int p = static_cast<int>(args.size());
  dvec3 b(0.0);
  for (int c = 0; c < 3; ++c)
    for (int m = 0; m <= deg; ++m) b[c] += kCoef[c][m] * elementary(args, m) / binom(p, m);
  return b;
}

// Controls of the B-spline of `order` over `knots` that equals poly(., deg):
// c_i = blossom(knots[i+1], ..., knots[i+order-1]).
std::vector<dvec3> blossom_controls(const std::vector<double>& knots, int order, int deg) {
  const size_t n = knots.size() - static_cast<size_t>(order);
  std::vector<dvec3> c;
  for (size_t i = 0; i < n; ++i)
    c.push_back(blossom(std::vector<double>(knots.begin() + static_cast<long>(i) + 1,
                                            knots.begin() + static_cast<long>(i) + order),
                        deg));
  return c;
}

void expect_near(const dvec3& a, const dvec3& b, double tol, const std::string& what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(a[c], b[c], tol * std::max(1.0, std::abs(b[c]))) << what << " coordinate " << c;
}

}  // namespace

TEST(BSpline, ReproducesPolynomialsOfDegreeBelowOrderOnNonuniformKnots) {
  // Nonuniform, with a double interior knot.
  const std::vector<std::vector<double>> knot_sets = {
      {0, 0.3, 0.7, 1.5, 2.0, 2.0, 3.1, 3.5, 4.8, 5.0, 5.9},
      {-1, -1, -1, -1, 0.25, 1.0, 2.5, 2.5, 2.5, 2.5},  // clamped
  };
  for (const auto& knots : knot_sets)
    for (int order = 2; order <= 4; ++order)
      for (int deg = 0; deg < order; ++deg) {
        std::vector<dvec3> c = blossom_controls(knots, order, deg);
        ASSERT_GE(c.size(), static_cast<size_t>(order));
        const double t0 = knots[static_cast<size_t>(order) - 1], t1 = knots[c.size()];
        for (int i = 0; i <= 200; ++i) {
          double t = t0 + (t1 - t0) * i / 200.0;
          expect_near(de_boor(c, order, knots, t), poly(t, deg), 1e-12,
                      "order " + std::to_string(order) + " degree " + std::to_string(deg) + " t=" + std::to_string(t));
        }
      }
}

TEST(BSpline, ReproducesACubicOnUniformDefaultKnots) {
  std::vector<double> u = uniform_knots(7, 4);
  ASSERT_EQ(u.size(), 11u);
  EXPECT_DOUBLE_EQ(u.front(), 0.0);
  EXPECT_DOUBLE_EQ(u.back(), 10.0);
  std::vector<dvec3> c = blossom_controls(u, 4, 3);
  BSplineBuild b = make_bspline(c, 4, {}, false);
  EXPECT_TRUE(b.warnings.empty());
  ASSERT_TRUE(b.curve.valid());
  EXPECT_DOUBLE_EQ(b.curve.t_min(), 3.0);
  EXPECT_DOUBLE_EQ(b.curve.t_max(), 7.0);
  std::vector<double> ts = bspline_sample_parameters(b.curve, 20);
  std::vector<dvec3> pts = sample_bspline(b.curve, 20);
  ASSERT_EQ(ts.size(), pts.size());
  ASSERT_EQ(pts.size(), 21u);  // 20 slices over the whole curve
  EXPECT_DOUBLE_EQ(ts[5], 4.0);  // evenly in t: every fifth sample on a knot
  for (size_t i = 0; i < pts.size(); ++i) expect_near(pts[i], poly(ts[i], 3), 1e-12, "sample " + std::to_string(i));
}

TEST(BSpline, UniformCubicStartsAtTheSixthsCombination) {
  // The corpus idiom: p_ p0 p1 collinear and evenly spaced make the cubic start at p0.
  std::vector<dvec3> c = {{0, 0, -1}, {0, 0, 0}, {0, 0, 1}, {1, 1, 2}, {2, 0, 2}};
  std::vector<dvec3> pts = sample_bspline(c, 4, {}, false, 8);
  ASSERT_EQ(pts.size(), 9u);
  expect_near(pts.front(), c[1], 1e-15, "start");
  expect_near(pts.back(), (c[2] + 4.0 * c[3] + c[4]) / 6.0, 1e-15, "end");
}

TEST(BSpline, ClampedKnotsInterpolateTheEndControls) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-3, 3);
  for (int order = 2; order <= 5; ++order)
    for (int n = order; n <= order + 4; ++n) {
      std::vector<dvec3> c;
      for (int i = 0; i < n; ++i) c.emplace_back(d(rng), d(rng), d(rng));
      std::vector<double> u = clamped_knots(n, order);
      ASSERT_EQ(u.size(), static_cast<size_t>(n + order));
      BSplineBuild b = make_bspline(c, order, u, false);
      EXPECT_TRUE(b.warnings.empty());
      expect_near(de_boor(b.curve, b.curve.t_min()), c.front(), 1e-12, "start");
      expect_near(de_boor(b.curve, b.curve.t_max()), c.back(), 1e-12, "end");
      std::vector<dvec3> pts = sample_bspline(b.curve, 3);
      ASSERT_EQ(pts.size(), 4u);
      expect_near(pts.front(), c.front(), 1e-12, "first sample");
      expect_near(pts.back(), c.back(), 1e-12, "last sample");
    }
}

TEST(BSpline, ClosedCurvesCloseWithOrderMinusTwoContinuity) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int order = 2; order <= 5; ++order)
    for (int n : {3, 5, 8}) {
      std::vector<dvec3> c;
      for (int i = 0; i < n; ++i) c.emplace_back(d(rng), d(rng), d(rng));
      // Uniform, and one nonuniform period extended periodically.
      std::vector<double> period = {0};
      for (int i = 0; i < n; ++i) period.push_back(period.back() + 0.5 + std::abs(d(rng)));
      for (const std::vector<double>& knots : {std::vector<double>{}, period}) {
        BSplineBuild b = make_bspline(c, order, knots, true);
        EXPECT_TRUE(b.warnings.empty()) << b.warnings.front();
        ASSERT_TRUE(b.curve.valid());
        EXPECT_EQ(b.curve.controls.size(), static_cast<size_t>(n + order - 1));
        BSpline der = b.curve;
        for (int r = 0; r <= order - 2; ++r) {
          dvec3 a = de_boor(der, der.t_min()), z = de_boor(der, der.t_max());
          expect_near(z, a, 1e-9, "derivative " + std::to_string(r) + " order " + std::to_string(order) +
                                      (knots.empty() ? " uniform" : " nonuniform"));
          der = bspline_derivative(der);
        }
        std::vector<dvec3> pts = sample_bspline(b.curve, 4 * n);
        ASSERT_EQ(pts.size(), static_cast<size_t>(4 * n + 1));
        EXPECT_EQ(pts.front(), pts.back());
      }
    }
}

TEST(BSpline, DerivativeMatchesThePolynomialsDerivative) {
  std::vector<double> knots = {0, 0.3, 0.7, 1.5, 2.0, 3.1, 3.5, 4.8, 5.0, 5.9};
  std::vector<dvec3> c = blossom_controls(knots, 4, 3);
  BSplineBuild b = make_bspline(c, 4, knots, false);
  BSpline d = bspline_derivative(b.curve);
  EXPECT_EQ(d.order, 3);
  for (int i = 0; i <= 50; ++i) {
    double t = b.curve.t_min() + (b.curve.t_max() - b.curve.t_min()) * i / 50.0;
    dvec3 expect(0.0);
    for (int k = 0; k < 3; ++k)
      expect[k] = kCoef[k][1] + 2 * kCoef[k][2] * t + 3 * kCoef[k][3] * t * t;
    expect_near(de_boor(d, t), expect, 1e-12, "t=" + std::to_string(t));
  }
}

TEST(BSpline, BadInputsAreReplacedWithWarnings) {
  std::vector<dvec3> c = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  BSplineBuild few = make_bspline(c, 4, {}, false);  // 3 points, order 4
  EXPECT_EQ(few.curve.order, 3);
  ASSERT_EQ(few.warnings.size(), 1u);
  EXPECT_TRUE(few.curve.valid());
  BSplineBuild count = make_bspline(c, 3, {0, 1, 2}, false);
  EXPECT_EQ(count.warnings.size(), 1u);
  EXPECT_EQ(count.curve.knots, uniform_knots(3, 3));
  BSplineBuild order = make_bspline(c, 3, {0, 1, 2, 3, 2, 1}, false);
  EXPECT_EQ(order.warnings.size(), 1u);
  BSplineBuild empty = make_bspline(c, 3, {0, 0, 0, 0, 0, 0}, false);
  EXPECT_EQ(empty.warnings.size(), 1u);
  EXPECT_TRUE(empty.curve.valid());
  BSplineBuild one = make_bspline({{1, 2, 3}}, 4, {}, false);
  EXPECT_FALSE(one.curve.valid());
  EXPECT_TRUE(sample_bspline(one.curve, 5).empty());
  BSplineBuild low = make_bspline(c, 1, {}, false);
  EXPECT_EQ(low.curve.order, 2);
  EXPECT_EQ(low.warnings.size(), 1u);
}

TEST(BSpline, FindSpanSkipsEmptySpans) {
  std::vector<double> u = {0, 0, 0, 1, 1, 2, 2, 2};  // order 3, 5 controls
  EXPECT_EQ(find_span(u, 3, 5, 0.0), 2);
  EXPECT_EQ(find_span(u, 3, 5, 0.5), 2);
  EXPECT_EQ(find_span(u, 3, 5, 1.0), 4);
  EXPECT_EQ(find_span(u, 3, 5, 2.0), 4);
  EXPECT_EQ(find_span(u, 3, 5, 9.0), 4);
  BSpline c;
  c.order = 3;
  c.knots = u;
  c.controls.assign(5, dvec3(0.0));
  std::vector<double> ts = bspline_sample_parameters(c, 4);
  EXPECT_EQ(ts, (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0}));
}

TEST(Bezier, EqualsTheBernsteinSum) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-5, 5);
  for (int n = 0; n <= 12; ++n) {
    std::vector<dvec3> c;
    for (int i = 0; i <= n; ++i) c.emplace_back(d(rng), d(rng), d(rng));
    for (int j = 0; j <= 40; ++j) {
      double t = j / 40.0;
      dvec3 sum(0.0);
      for (int i = 0; i <= n; ++i) sum += bernstein(n, i, t) * c[static_cast<size_t>(i)];
      expect_near(de_casteljau(c, t), sum, 1e-12, "degree " + std::to_string(n));
    }
  }
}

TEST(Bezier, ReproducesTheTwistedCubic) {
  // (t, t^2, t^3) has the Bezier controls of its blossom at (0,0,0), (0,0,1), (0,1,1), (1,1,1).
  std::vector<dvec3> c = {{0, 0, 0}, {1.0 / 3, 0, 0}, {2.0 / 3, 1.0 / 3, 0}, {1, 1, 1}};
  std::vector<dvec3> pts = sample_bezier(c, 10);
  ASSERT_EQ(pts.size(), 11u);
  for (int i = 0; i <= 10; ++i) {
    double t = i / 10.0;
    expect_near(pts[static_cast<size_t>(i)], dvec3(t, t * t, t * t * t), 1e-12, "t=" + std::to_string(t));
  }
  std::vector<dvec3> dc = bezier_derivative(c);
  ASSERT_EQ(dc.size(), 3u);
  for (int i = 0; i <= 10; ++i) {
    double t = i / 10.0;
    expect_near(de_casteljau(dc, t), dvec3(1, 2 * t, 3 * t * t), 1e-12, "derivative t=" + std::to_string(t));
  }
}

TEST(Bezier, InterpolatesItsEndsAndSamplesTheWholeCurve) {
  std::vector<dvec3> c = {{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 0}, {5, 1, 1}};
  std::vector<dvec3> pts = sample_bezier(c, 7);
  ASSERT_EQ(pts.size(), 8u);
  EXPECT_EQ(pts.front(), c.front());
  EXPECT_EQ(pts.back(), c.back());
  EXPECT_EQ(sample_bezier(c, 0).size(), 2u);  // slices < 1 reads as 1
  EXPECT_TRUE(sample_bezier({}, 5).empty());
}

// A closed Bezier curve (beziercurve closed) is the Bezier curve of the controls with
// the first appended: a cubic loop p(t), p(0) = p(1), is reproduced from its first
// three Bezier controls (blossoms p(0,0,0), p(0,0,1), p(0,1,1); the fourth, p(1,1,1),
// is p(0,0,0) again).
TEST(Bezier, ClosedCurveReproducesACubicLoop) {
  // x = 9t - 18t^2 + 9t^3, y = 9t^2 - 9t^3, z = 2t - 2t^2 + 0 t^3: all vanish at 0 and 1.
  const double a[3][4] = {{0, 9, -18, 9}, {0, 0, 9, -9}, {0, 2, -2, 0}};
  auto p = [&](double t) {
    dvec3 v(0.0);
    for (int c = 0; c < 3; ++c) v[c] = a[c][0] + t * (a[c][1] + t * (a[c][2] + t * a[c][3]));
    return v;
  };
  auto dp = [&](double t) {
    dvec3 v(0.0);
    for (int c = 0; c < 3; ++c) v[c] = a[c][1] + t * (2 * a[c][2] + t * 3 * a[c][3]);
    return v;
  };
  // Bezier control i of a cubic: sum over m of a_m C(i, m) / C(3, m).
  const double C[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  std::vector<dvec3> open;
  for (int i = 0; i < 3; ++i) {
    dvec3 b(0.0);
    for (int c = 0; c < 3; ++c)
      for (int m = 0; m <= 3; ++m) b[c] += a[c][m] * C[i][m] / C[3][m];
    open.push_back(b);
  }
  const std::vector<dvec3> closed = close_bezier_controls(open);
  ASSERT_EQ(closed.size(), 4u);
  EXPECT_EQ(closed.back(), closed.front());
  const std::vector<dvec3> pts = sample_bezier(closed, 20);
  ASSERT_EQ(pts.size(), 21u);
  EXPECT_EQ(pts.back(), pts.front());  // exactly closed
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    expect_near(pts[static_cast<size_t>(i)], p(t), 1e-12, "t=" + std::to_string(t));
    expect_near(de_casteljau(bezier_derivative(closed), t), dp(t), 1e-12, "derivative t=" + std::to_string(t));
  }
  // Already closed: unchanged. Too short to close: unchanged.
  EXPECT_EQ(close_bezier_controls(closed), closed);
  EXPECT_EQ(close_bezier_controls({dvec3(1, 2, 3)}).size(), 1u);
}

TEST(Bezier, ClosedCurveIsSmoothWhereItClosesExactlyWhenP0IsTheMidpoint) {
  // End tangents (n+1)(P1 - P0) and (n+1)(P0 - Pn): equal iff P0 = (P1 + Pn) / 2.
  const std::vector<dvec3> smooth = close_bezier_controls({{0, 0, 0}, {1, 1, 0}, {2, -1, 1}, {-1, -1, 0}});
  const std::vector<dvec3> d = bezier_derivative(smooth);
  expect_near(de_casteljau(d, 0), de_casteljau(d, 1), 1e-12, "smooth");
  expect_near(de_casteljau(d, 0), dvec3(4, 4, 0), 1e-12, "(n+1)(P1 - P0)");
  const std::vector<dvec3> corner = close_bezier_controls({{0, 0, 0}, {1, 1, 0}, {2, -1, 1}, {-1, -2, 0}});
  const std::vector<dvec3> dc = bezier_derivative(corner);
  EXPECT_GT(glm::length(de_casteljau(dc, 0) - de_casteljau(dc, 1)), 1.0);
}
