// The classic failure cases of naive predicates (Kettner et al., "Classroom examples
// of robustness problems in geometric computations"): points perturbed by a few ulps
// (about 1e-17 relative) around a collinear, cocircular or coplanar configuration.
// The reference is the determinant evaluated exactly in rationals (CGAL::Gmpq).
// FloatNaive must get some of them wrong (else the test proves nothing), Float and
// Exact must get every one right.
#include <CGAL/Gmpq.h>
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "geom/predicates.h"
#include "geom/predicates_inline.h"

using slv::geom::Accuracy;
using Q = CGAL::Gmpq;

namespace {

int sgn(const Q& q) { return q > 0 ? 1 : (q < 0 ? -1 : 0); }

int exact_orient2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  Q ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y);
  return sgn((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
}

int exact_incircle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  Q adx = Q(a.x) - Q(d.x), ady = Q(a.y) - Q(d.y);
  Q bdx = Q(b.x) - Q(d.x), bdy = Q(b.y) - Q(d.y);
  Q cdx = Q(c.x) - Q(d.x), cdy = Q(c.y) - Q(d.y);
  Q al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  return sgn(al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) +
             cl * (adx * bdy - bdx * ady));
}

int exact_orient3d(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d) {
  Q ux = Q(b.x) - Q(a.x), uy = Q(b.y) - Q(a.y), uz = Q(b.z) - Q(a.z);
  Q vx = Q(c.x) - Q(a.x), vy = Q(c.y) - Q(a.y), vz = Q(c.z) - Q(a.z);
  Q wx = Q(d.x) - Q(a.x), wy = Q(d.y) - Q(a.y), wz = Q(d.z) - Q(a.z);
  // (u x v) . w
  return sgn((uy * vz - uz * vy) * wx + (uz * vx - ux * vz) * wy + (ux * vy - uy * vx) * wz);
}

struct Tally {
  int wrong_naive = 0, wrong_float = 0, wrong_exact = 0, zeros = 0, total = 0;
};

// Shifts x by k units in the last place.
double ulps(double x, int k) {
  for (; k > 0; --k) x = std::nextafter(x, INFINITY);
  for (; k < 0; ++k) x = std::nextafter(x, -INFINITY);
  return x;
}

}  // namespace

TEST(GeomPredicates, SignConventions) {
  const glm::dvec2 a{0, 0}, b{1, 0}, c{0, 1};
  for (auto acc : {Accuracy::FloatNaive, Accuracy::Float, Accuracy::Exact}) {
    EXPECT_EQ(slv::geom::orient2d(a, b, c, acc), 1);
    EXPECT_EQ(slv::geom::orient2d(a, c, b, acc), -1);
    EXPECT_EQ(slv::geom::orient2d(a, b, {2, 0}, acc), 0);
    EXPECT_EQ(slv::geom::incircle(a, b, c, {0.5, 0.5}, acc), 1);
    EXPECT_EQ(slv::geom::incircle(a, b, c, {2, 2}, acc), -1);
    EXPECT_EQ(slv::geom::incircle(a, b, c, {1, 1}, acc), 0);
    // d above the plane z = 0 that (b-a)x(c-a) = +z points to.
    const glm::dvec3 A{0, 0, 0}, B{1, 0, 0}, C{0, 1, 0};
    EXPECT_EQ(slv::geom::orient3d(A, B, C, {0.2, 0.2, 1}, acc), 1);
    EXPECT_EQ(slv::geom::orient3d(A, B, C, {0.2, 0.2, -1}, acc), -1);
    EXPECT_EQ(slv::geom::orient3d(A, B, C, {5, 7, 0}, acc), 0);
  }
}

TEST(GeomPredicates, NearlyCollinearOrient2d) {
  // Kettner's example: p = (0.5 + x, 0.5 + y) for x, y on a 2^-53 grid, q = (12, 12),
  // r = (24, 24). The exact answer is a fine pattern of -1/0/1 the naive one blurs.
  const glm::dvec2 q{12, 12}, r{24, 24};
  Tally t;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const glm::dvec2 p{ulps(0.5, i), ulps(0.5, j)};
      const int ref = exact_orient2d(p, q, r);
      t.total++;
      t.zeros += ref == 0;
      t.wrong_naive += slv::geom::orient2d(p, q, r, Accuracy::FloatNaive) != ref;
      t.wrong_float += slv::geom::orient2d(p, q, r, Accuracy::Float) != ref;
      t.wrong_exact += slv::geom::orient2d(p, q, r, Accuracy::Exact) != ref;
    }
  }
  EXPECT_GT(t.wrong_naive, 0) << "naive orient2d should fail on this input";
  EXPECT_GT(t.zeros, 0);
  EXPECT_EQ(t.wrong_float, 0);
  EXPECT_EQ(t.wrong_exact, 0);
}

TEST(GeomPredicates, NearlyCocircularIncircle) {
  // Four points on a circle of radius 1 around (1000.1, 2000.3), the fourth moved by a
  // few ulps (about 1e-17 of its coordinates' scale... 1e-13 absolute here).
  const glm::dvec2 o{1000.1, 2000.3};
  const glm::dvec2 a = o + glm::dvec2{1, 0}, b = o + glm::dvec2{0, 1}, c = o + glm::dvec2{-1, 0};
  Tally t;
  for (int i = -24; i < 24; ++i) {
    for (int j = -24; j < 24; ++j) {
      const glm::dvec2 d{ulps(o.x + 0.6, i), ulps(o.y - 0.8, j)};
      const int ref = exact_incircle(a, b, c, d);
      t.total++;
      t.wrong_naive += slv::geom::incircle(a, b, c, d, Accuracy::FloatNaive) != ref;
      t.wrong_float += slv::geom::incircle(a, b, c, d, Accuracy::Float) != ref;
      t.wrong_exact += slv::geom::incircle(a, b, c, d, Accuracy::Exact) != ref;
    }
  }
  EXPECT_GT(t.wrong_naive, 0) << "naive incircle should fail on this input";
  EXPECT_EQ(t.wrong_float, 0);
  EXPECT_EQ(t.wrong_exact, 0);
}

TEST(GeomPredicates, ExactlyCocircularIntegerGrid) {
  // Integer grid points: many exactly cocircular quadruples, all with exact sign 0.
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y) {
      const glm::dvec2 a{0, 0}, b{1, 0}, c{1, 1}, d{0, 1};
      const glm::dvec2 s{x * 1e8 + 0.5, y * 1e8 + 0.25};
      EXPECT_EQ(slv::geom::incircle(a + s, b + s, c + s, d + s, Accuracy::Float), 0);
      EXPECT_EQ(exact_incircle(a + s, b + s, c + s, d + s), 0);
    }
}

TEST(GeomPredicates, NearlyCoplanarOrient3d) {
  const glm::dvec3 a{0.1, 0.2, 0.3}, b{12.7, 3.1, 9.9}, c{3.3, 17.1, 5.5};
  // d on the line through a and a point of the plane, then moved by ulps.
  const glm::dvec3 m = (a + b + c) / 3.0;
  Tally t;
  for (int i = -16; i < 16; ++i)
    for (int j = -16; j < 16; ++j) {
      const glm::dvec3 d{ulps(m.x, i), ulps(m.y, j), m.z};
      const int ref = exact_orient3d(a, b, c, d);
      t.total++;
      t.wrong_naive += slv::geom::orient3d(a, b, c, d, Accuracy::FloatNaive) != ref;
      t.wrong_float += slv::geom::orient3d(a, b, c, d, Accuracy::Float) != ref;
      t.wrong_exact += slv::geom::orient3d(a, b, c, d, Accuracy::Exact) != ref;
    }
  EXPECT_GT(t.wrong_naive, 0) << "naive orient3d should fail on this input";
  EXPECT_EQ(t.wrong_float, 0);
  EXPECT_EQ(t.wrong_exact, 0);
}

TEST(GeomPredicates, RandomAgreeWithExact) {
  // Away from degeneracy all three accuracies agree with the exact sign.
  uint64_t s = 12345;
  auto rnd = [&] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * 0x1.0p-53 * 2 - 1;
  };
  for (int k = 0; k < 2000; ++k) {
    glm::dvec2 a{rnd(), rnd()}, b{rnd(), rnd()}, c{rnd(), rnd()}, d{rnd(), rnd()};
    const int o = exact_orient2d(a, b, c);
    EXPECT_EQ(slv::geom::orient2d(a, b, c, Accuracy::Float), o);
    if (o < 0) std::swap(b, c);
    EXPECT_EQ(slv::geom::incircle(a, b, c, d, Accuracy::Float), exact_incircle(a, b, c, d));
    glm::dvec3 A{rnd(), rnd(), rnd()}, B{rnd(), rnd(), rnd()}, C{rnd(), rnd(), rnd()},
        D{rnd(), rnd(), rnd()};
    EXPECT_EQ(slv::geom::orient3d(A, B, C, D, Accuracy::Float), exact_orient3d(A, B, C, D));
    EXPECT_EQ(slv::geom::orient3d(A, B, C, D, Accuracy::FloatNaive),
              exact_orient3d(A, B, C, D));
  }
}

TEST(GeomPredicates, RepeatedPointIsZeroAtEveryAccuracy) {
  // A repeated point makes the determinant exactly 0. Float and Exact answer it
  // before the exact fallback (the filter cannot certify a zero); FloatNaive has no
  // such test and relies on its products cancelling exactly, which this checks too.
  // Large, offset coordinates so that the products are rounded.
  uint64_t s = 777;
  auto rnd = [&] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return 1e6 + double(s >> 11) * 0x1.0p-53 * 3.7;
  };
  using slv::geom::incircle_t;
  using slv::geom::orient2d_t;
  for (int k = 0; k < 500; ++k) {
    const glm::dvec2 a{rnd(), rnd()}, b{rnd(), rnd()}, c{rnd(), rnd()};
    int nonzero = 0;
    auto all = [&](auto f) {
      nonzero += f(std::integral_constant<Accuracy, Accuracy::FloatNaive>{}) != 0;
      nonzero += f(std::integral_constant<Accuracy, Accuracy::Float>{}) != 0;
      nonzero += f(std::integral_constant<Accuracy, Accuracy::Exact>{}) != 0;
    };
    all([&](auto t) { return orient2d_t<decltype(t)::value>(a, a, b); });
    all([&](auto t) { return orient2d_t<decltype(t)::value>(a, b, b); });
    all([&](auto t) { return orient2d_t<decltype(t)::value>(a, b, a); });
    all([&](auto t) { return incircle_t<decltype(t)::value>(a, a, b, c); });
    all([&](auto t) { return incircle_t<decltype(t)::value>(a, b, b, c); });
    all([&](auto t) { return incircle_t<decltype(t)::value>(a, b, c, c); });
    all([&](auto t) { return incircle_t<decltype(t)::value>(a, b, a, c); });
    all([&](auto t) { return incircle_t<decltype(t)::value>(a, b, c, a); });
    all([&](auto t) { return incircle_t<decltype(t)::value>(a, b, c, b); });
    EXPECT_EQ(nonzero, 0) << k;
    // The distinct triple still gets its exact sign (the shortcut is only for repeats).
    EXPECT_EQ(orient2d_t<Accuracy::Float>(a, b, c), exact_orient2d(a, b, c));
    // orient3d: every pair of the four repeated.
    using slv::geom::orient3d_t;
    const glm::dvec3 p{rnd(), rnd(), rnd()}, q{rnd(), rnd(), rnd()}, r{rnd(), rnd(), rnd()};
    nonzero = 0;
    all([&](auto t) { return orient3d_t<decltype(t)::value>(p, p, q, r); });
    all([&](auto t) { return orient3d_t<decltype(t)::value>(p, q, p, r); });
    all([&](auto t) { return orient3d_t<decltype(t)::value>(p, q, r, p); });
    all([&](auto t) { return orient3d_t<decltype(t)::value>(p, q, q, r); });
    all([&](auto t) { return orient3d_t<decltype(t)::value>(p, q, r, q); });
    all([&](auto t) { return orient3d_t<decltype(t)::value>(p, q, r, r); });
    EXPECT_EQ(nonzero, 0) << k;
  }
}

TEST(GeomPredicates, CircumcenterExactIsCorrectlyRounded) {
  // A thin triangle where the double formula loses digits; the Exact construction
  // must be within one rounding of the rational circumcentre.
  const glm::dvec2 a{0.1, 0.1}, b{0.3, 0.1 + 1e-9}, c{0.2 + 1e-12, 0.1 + 3e-9};
  const Q ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y);
  const Q bxr = bx - ax, byr = by - ay, cxr = cx - ax, cyr = cy - ay;
  const Q d = Q(2) * (bxr * cyr - byr * cxr);
  const Q b2 = bxr * bxr + byr * byr, c2 = cxr * cxr + cyr * cyr;
  const double ux = CGAL::to_double(ax + (cyr * b2 - byr * c2) / d);
  const double uy = CGAL::to_double(ay + (bxr * c2 - cxr * b2) / d);
  const glm::dvec2 e = slv::geom::circumcenter(a, b, c, Accuracy::Exact);
  EXPECT_LE(std::fabs(e.x - ux), 2 * std::fabs(std::nextafter(ux, INFINITY) - ux));
  EXPECT_LE(std::fabs(e.y - uy), 2 * std::fabs(std::nextafter(uy, INFINITY) - uy));
  const glm::dvec2 f = slv::geom::circumcenter(a, b, c, Accuracy::Float);
  EXPECT_NEAR(f.x, ux, 1e-3 * std::fabs(ux));  // float: close, not exact
}

TEST(GeomPredicates, Collinear3dIsExact) {
  using slv::geom::collinear3d_t;
  // Points on a line with integer steps far from the origin are exactly collinear;
  // one ulp off any coordinate of the middle one is not.
  const glm::dvec3 a{1e6 + 3, -5e5 - 5, 7e5 + 7}, d{2, 1, -4};
  for (int k = 1; k < 50; ++k) {
    const glm::dvec3 b = a + double(k) * d, c = a + double(2 * k + 1) * d;
    EXPECT_TRUE(collinear3d_t<Accuracy::Float>(a, b, c)) << k;
    EXPECT_TRUE(collinear3d_t<Accuracy::Exact>(a, b, c)) << k;
    for (int axis = 0; axis < 3; ++axis) {
      glm::dvec3 off = b;
      off[axis] = std::nextafter(off[axis], 1e9);
      EXPECT_FALSE(collinear3d_t<Accuracy::Float>(a, off, c)) << k << " axis " << axis;
    }
  }
}
