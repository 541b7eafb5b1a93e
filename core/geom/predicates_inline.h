// Inline, accuracy-templated forms of the predicates in predicates.h, for the inner
// loops of the hull and Delaunay algorithms (one call per decision, millions of them).
//
// The Float/Exact filter is Shewchuk's static error bound ("Adaptive precision
// floating-point arithmetic and fast robust geometric predicates", 1997, stage A):
// when |det| exceeds the bound the double sign is provably right; otherwise (about
// one call in 10^4 on random data, every call on exactly degenerate data) the exact
// fallback in predicates_cgal.cpp decides. Tiny magnitudes (where underflow would
// void the bound) and overflow (inf/NaN) also go to the exact path.
#pragma once

#include <cmath>

#include "geom/predicates.h"

namespace slv::geom {
namespace detail {
// Exact signs (CGAL filtered kernels, predicates_cgal.cpp). Return -1, 0, 1.
int orient2d_exact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
int incircle_exact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                   const glm::dvec2& d);
int orient3d_exact(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                   const glm::dvec3& d);
glm::dvec2 circumcenter_exact(const glm::dvec2& a, const glm::dvec2& b,
                              const glm::dvec2& c);

inline constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
inline constexpr double kCcwBound = (3.0 + 16.0 * kEps) * kEps;
inline constexpr double kO3dBound = (7.0 + 56.0 * kEps) * kEps;
inline constexpr double kIccBound = (10.0 + 96.0 * kEps) * kEps;
inline constexpr double kTiny = 1e-280;  // below this, rounding may underflow

inline int sign_of(double v) { return (v > 0) - (v < 0); }
// |det| > bound, and the bound not lost to underflow: the filter's one question, asked
// as one branch. (Spelled det > bound || -det > bound it compiled to a branch on the
// sign of det first, which is a coin toss in the Delaunay merges: a mispredicted
// branch in every predicate.) NaN compares false, so inf/NaN inputs take the exact
// path.
inline bool certain(double det, double bound) { return (std::fabs(det) > bound) & (bound > kTiny); }
}  // namespace detail

template <Accuracy A>
inline int orient2d_t(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double l = (a.x - c.x) * (b.y - c.y);
  const double r = (a.y - c.y) * (b.x - c.x);
  const double det = l - r;
  if constexpr (A == Accuracy::FloatNaive) {
    return detail::sign_of(det);
  } else {
    const double bound = detail::kCcwBound * (std::fabs(l) + std::fabs(r));
    if (detail::certain(det, bound)) return detail::sign_of(det);
    // A repeated point makes the determinant exactly 0, which no error bound can
    // certify: answered here, not by the exact fallback (Delaunay's merges and flips
    // ask such questions all the time around vertices of degree 2). Only filter
    // failures pay for the test. FloatNaive needs none: its products cancel exactly.
    if (a == b || b == c || a == c) return 0;
    return detail::orient2d_exact(a, b, c);
  }
}

template <Accuracy A>
inline int incircle_t(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                      const glm::dvec2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) +
                     clift * (adxbdy - bdxady);
  if constexpr (A == Accuracy::FloatNaive) {
    return detail::sign_of(det);
  } else {
    const double perm = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                        (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                        (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
    const double bound = detail::kIccBound * perm;
    if (detail::certain(det, bound)) return detail::sign_of(det);
    // A repeated point: two equal rows, determinant exactly 0 (see orient2d_t).
    if (a == b || a == c || a == d || b == c || b == d || c == d) return 0;
    return detail::incircle_exact(a, b, c, d);
  }
}

// Sign convention of predicates.h: > 0 when d is on the side (b-a)x(c-a) points to.
template <Accuracy A>
inline int orient3d_t(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                      const glm::dvec3& d) {
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  // Shewchuk's determinant det[a-d; b-d; c-d] is the negative of ours.
  const double det = -(adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) +
                       cdz * (adxbdy - bdxady));
  if constexpr (A == Accuracy::FloatNaive) {
    return detail::sign_of(det);
  } else {
    const double perm = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                        (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                        (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
    const double bound = detail::kO3dBound * perm;
    if (detail::certain(det, bound)) return detail::sign_of(det);
    // A repeated point: two equal rows, determinant exactly 0 (see orient2d_t); the
    // hull's flat-vertex test asks such questions of every vertex's star.
    if (a == b || a == c || a == d || b == c || b == d || c == d) return 0;
    return detail::orient3d_exact(a, b, c, d);
  }
}

// Collinearity of three points in space: exactly when all three coordinate projections
// are collinear (dropping a coordinate is exact, so this is as exact as orient2d_t).
template <Accuracy A>
inline bool collinear3d_t(const glm::dvec3& x, const glm::dvec3& y, const glm::dvec3& z) {
  return orient2d_t<A>({x.x, x.y}, {y.x, y.y}, {z.x, z.y}) == 0 &&
         orient2d_t<A>({x.y, x.z}, {y.y, y.z}, {z.y, z.z}) == 0 &&
         orient2d_t<A>({x.z, x.x}, {y.z, y.x}, {z.z, z.x}) == 0;
}

// Circumcentre in doubles, relative to a (which keeps the cancellation small).
inline glm::dvec2 circumcenter_float(const glm::dvec2& a, const glm::dvec2& b,
                                     const glm::dvec2& c) {
  const double bx = b.x - a.x, by = b.y - a.y;
  const double cx = c.x - a.x, cy = c.y - a.y;
  const double d = 2.0 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  return {a.x + (cy * b2 - by * c2) / d, a.y + (bx * c2 - cx * b2) / d};
}

}  // namespace slv::geom
