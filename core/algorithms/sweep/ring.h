// How one ring of a sweep is placed (internal to slv_sweep; sweep.h "Frames" and
// "Controlpoints"): the section the ring carries (the sweep's, or a blend of two key
// sections) and the two world axes its x and y run along (the frame turned by the
// ring's angle, tilted, scaled). Header-only so that the position writer inlines it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "algorithms/sweep/sweep.h"

namespace slv::algo::ring {

inline constexpr double kDeg = std::numbers::pi / 180;

// sin and cos of x, |x| < 2^40, to within a couple of units in the last place: x less
// the nearest multiple k of pi/2 (Cody-Waite: pi/2 in a 33-bit and a 53-bit part, as
// fdlibm's __ieee754_rem_pio2 does for medium arguments), then Taylor polynomials on
// [-pi/4, pi/4] to the x^17 and x^18 terms (remainders below 1e-18). glibc's sincos
// took a quarter of the twist update's time (10^5 calls); this is a few FMAs.
inline void fast_sincos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e12)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
  constexpr double kRound = 6755399441055744.0;            // 1.5 * 2^52: round to integer
  const double k = (x * kTwoOverPi + kRound) - kRound;
  const double r = (x - k * kPio2Hi) - k * kPio2Lo;
  const double r2 = r * r;
  const double sp =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 +
                     r2 * (-1.0 / 5040 +
                           r2 * (1.0 / 362880 +
                                 r2 * (-1.0 / 39916800 +
                                       r2 * (1.0 / 6227020800.0 +
                                             r2 * (-1.0 / 1307674368000.0 + r2 * (1.0 / 355687428096000.0))))))));
  const double cp =
      1 + r2 * (-0.5 +
                r2 * (1.0 / 24 +
                      r2 * (-1.0 / 720 +
                            r2 * (1.0 / 40320 +
                                  r2 * (-1.0 / 3628800 +
                                        r2 * (1.0 / 479001600.0 +
                                              r2 * (-1.0 / 87178291200.0 +
                                                    r2 * (1.0 / 20922789888000.0 +
                                                          r2 * (-1.0 / 6402373705728000.0)))))))));
  switch (static_cast<long long>(k) & 3) {
    case 0: s = sp, c = cp; break;
    case 1: s = cp, c = -sp; break;
    case 2: s = -sp, c = -cp; break;
    default: s = -cp, c = sp; break;
  }
}

inline glm::dvec2 scale_at(const SweepInput& in, size_t i) { return in.scale.empty() ? glm::dvec2(1) : in.scale[i]; }
inline double rotation_at(const SweepInput& in, size_t i) { return in.rotation.empty() ? 0.0 : in.rotation[i]; }
inline glm::dvec2 tilt_at(const SweepInput& in, size_t i) { return in.tilt.empty() ? glm::dvec2(0) : in.tilt[i]; }

// The number of key sections (0 without them).
inline size_t key_count(const SweepInput& in) {
  return in.section.empty() ? 0 : in.section_keys.size() / in.section.size();
}

// The section of ring i: point j is a[j] + w (b[j] - a[j]); w = 0 and a = b without keys.
struct Section {
  const glm::dvec2* a = nullptr;
  const glm::dvec2* b = nullptr;
  double w = 0;
  glm::dvec2 point(size_t j) const { return w == 0 ? a[j] : a[j] + w * (b[j] - a[j]); }
};

inline Section section_of(const SweepInput& in, size_t i) {
  const size_t keys = key_count(in), nc = in.section.size();
  if (keys == 0) return {in.section.data(), in.section.data(), 0};
  const double u = std::clamp(in.section_at[i], 0.0, double(keys));
  size_t k = std::min(size_t(u), keys - 1);
  double w = u - double(k);
  if (w >= 1) w = 1;  // u = keys: the end of the last key's blend back to key 0
  const size_t k1 = (k + 1) % keys;
  const glm::dvec2* base = in.section_keys.data();
  return {base + k * nc, base + k1 * nc, w};
}

// Ring axes of sample i: a section point (x, y) goes to p + x * a + y * b. In the
// frame's axes (x along n, y along b, z along t) the point is scaled (sx x, sy y, 0),
// tilted about x by rx and then about y by ry (the controlpoint's rotate), and turned
// about t by theta (azimuth, the controlpoint's rz, twist and closing correction):
//   Rz(theta) Ry(ry) Rx(rx) (sx x, sy y, 0).
inline void axes(const SweepInput& in, const SweepFrame& fr, double theta, size_t i, glm::dvec3& a, glm::dvec3& b) {
  const glm::dvec2 s = scale_at(in, i);
  double c, sn;
  fast_sincos(theta, sn, c);
  const glm::dvec3 u = c * fr.n + sn * fr.b;  // the section's x and y turned by theta
  const glm::dvec3 v = c * fr.b - sn * fr.n;
  if (in.tilt.empty()) {
    a = s.x * u;
    b = s.y * v;
    return;
  }
  const glm::dvec2 t = in.tilt[i] * kDeg;
  double sx, cx, sy, cy;
  fast_sincos(t.x, sx, cx);
  fast_sincos(t.y, sy, cy);
  // Ry Rx e1 = (cy, 0, -sy); Ry Rx e2 = (sy sx, cx, cy sx), in (u, v, t).
  a = s.x * (cy * u - sy * fr.t);
  b = s.y * (sy * sx * u + cx * v + cy * sx * fr.t);
}

// The signed area (counter-clockwise positive) and area centroid of a closed polygon,
// about its vertex mean for accuracy; the centroid is the vertex mean when the area is
// below `eps_area`.
struct Shape {
  double area = 0;
  glm::dvec2 centroid{0};
};
template <class PointAt>
Shape shape(size_t n, PointAt point, double eps_area) {
  glm::dvec2 mean{0};
  for (size_t j = 0; j < n; ++j) mean += point(j);
  mean /= double(std::max<size_t>(n, 1));
  double a2 = 0;
  glm::dvec2 c{0};
  for (size_t j = 0; j < n; ++j) {
    const glm::dvec2 p = point(j) - mean, q = point((j + 1) % n) - mean;
    const double w = p.x * q.y - p.y * q.x;
    a2 += w;
    c += w * (p + q);
  }
  if (std::abs(a2) > 2 * eps_area) return {a2 / 2, mean + c / (3 * a2)};
  return {0, mean};
}

}  // namespace slv::algo::ring
