// Sweep frames (sweep.h): tangents, Frenet-like frames with a transport fallback, and
// rotation-minimising frames by double reflection (Wang, Juettler, Zheng, Liu 2008).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "algorithms/sweep/sweep.h"

namespace slv::algo {

namespace {

using glm::dvec3;

// Below this the tangent's change is taken as no curvature (unit tangents: an angle of
// 1e-9 radians between the neighbours' tangents).
constexpr double kCurvatureEps = 1e-9;

// The world axis least aligned with t (ties: x, then y, then z), made normal to t.
dvec3 least_aligned_normal(const dvec3& t) {
  const double ax = std::abs(t.x), ay = std::abs(t.y), az = std::abs(t.z);
  dvec3 e{1, 0, 0};
  if (ay < ax && ay <= az) e = {0, 1, 0};
  else if (az < ax && az < ay) e = {0, 0, 1};
  const dvec3 q = e - glm::dot(e, t) * t;
  const double l = glm::length(q);
  return l > 0 ? q / l : dvec3{1, 0, 0};
}

// r made unit and normal to t; the axis fallback if r is (nearly) along t.
dvec3 normal_to(const dvec3& r, const dvec3& t) {
  const dvec3 q = r - glm::dot(r, t) * t;
  const double l = glm::length(q);
  if (!(l > 1e-12)) return least_aligned_normal(t);
  return q / l;
}

// One double-reflection step (Wang et al. 2008, algorithm "double reflection"): the
// reference vector r0 at (x0, t0) carried to (x1, t1). A zero chord skips the first
// reflection; an unchanged tangent skips the second.
dvec3 reflect_step(const dvec3& x0, const dvec3& x1, const dvec3& t0, const dvec3& t1,
                   const dvec3& r0, double chord_eps2, bool renormalize = true) {
  const dvec3 v1 = x1 - x0;
  const double c1 = glm::dot(v1, v1);
  dvec3 rl = r0, tl = t0;
  if (c1 > chord_eps2) {
    rl = r0 - (2 / c1) * glm::dot(v1, r0) * v1;
    tl = t0 - (2 / c1) * glm::dot(v1, t0) * v1;
  }
  const dvec3 v2 = t1 - tl;
  const double c2 = glm::dot(v2, v2);
  const dvec3 r1 = c2 > 1e-30 ? rl - (2 / c2) * glm::dot(v2, rl) * v2 : rl;
  // Reflections keep r unit and normal to t up to rounding: the projection removes the
  // normal drift every step, the (slower, sqrt and division) normalisation is done
  // every few steps by the caller's choice.
  if (renormalize) return normal_to(r1, t1);
  return r1 - glm::dot(r1, t1) * t1;
}

SweepFrame make_frame(const dvec3& t, const dvec3& n) { return {t, n, glm::cross(t, n)}; }

dvec3 unit_or_zero(const dvec3& v) {
  const double l = glm::length(v);
  return l > 0 ? v / l : dvec3(0);
}

}  // namespace

SweepFrames sweep_frames(std::span<const glm::dvec3> path, std::span<const glm::dvec3> tangents,
                         bool closed, bool minimize_torsion) {
  SweepFrames f;
  sweep_frames(path, tangents, closed, minimize_torsion, f);
  return f;
}

void sweep_frames(std::span<const glm::dvec3> path, std::span<const glm::dvec3> tangents,
                  bool closed, bool minimize_torsion, SweepFrames& out) {
  const size_t n = path.size();
  out.frames.resize(n);
  out.arc_length.resize(n);
  out.length = 0;
  out.closing_angle = 0;
  out.repeated_samples = 0;
  out.warnings.clear();
  if (n == 0) return;
  if (n < 3) closed = false;

  // Size of the path, for the "same place" tolerance.
  dvec3 lo = path[0], hi = path[0];
  for (const dvec3& p : path) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double eps = 1e-12 * extent;
  const double eps2 = eps * eps;

  // Arc length.
  out.arc_length[0] = 0;
  for (size_t i = 1; i < n; ++i) out.arc_length[i] = out.arc_length[i - 1] + glm::length(path[i] - path[i - 1]);
  out.length = out.arc_length[n - 1] + (closed ? glm::length(path[0] - path[n - 1]) : 0.0);

  // Keys: the first sample of each run of samples at one place.
  // (Working arrays live in out.scratch, so that a frame update does not allocate.)
  SweepFrames::Scratch& w = out.scratch;
  std::vector<uint32_t>& keys = w.keys;
  std::vector<uint32_t>& key_of = w.key_of;
  keys.clear();
  key_of.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const dvec3 dk = i == 0 ? dvec3(0) : path[i] - path[keys.back()];
    if (i == 0 || glm::dot(dk, dk) > eps2) keys.push_back(uint32_t(i));
    else ++out.repeated_samples;
    key_of[i] = uint32_t(keys.size() - 1);
  }
  const size_t m = keys.size();
  // A closed path whose last samples repeat the first: those join the first key.
  const bool wrap_dup = closed && m > 1 && glm::length(path[keys[m - 1]] - path[0]) <= eps;
  const size_t mc = wrap_dup ? m - 1 : m;
  if (out.repeated_samples > 0)
    out.warnings.push_back(std::to_string(out.repeated_samples) +
                           " repeated path samples (zero-length segments): their rings coincide");
  if (wrap_dup)
    out.warnings.push_back("closed path: the last sample repeats the first (the closing strip has zero length)");

  // Tangents per key (estimated).
  std::vector<dvec3>& key_t = w.key_t;
  key_t.assign(m, dvec3{0, 0, 1});
  std::vector<double>& d = w.d;  // chord lengths between keys (key k to k + 1, cyclic if closed)
  d.clear();
  size_t cusps = 0;
  if (mc == 1) {
    out.warnings.push_back("the path has zero length (every sample at one point): frames along the world axes");
  } else {
    auto K = [&](size_t k) { return path[keys[k % mc]]; };
    const size_t chords = closed ? mc : mc - 1;
    std::vector<dvec3>& u = w.u;
    u.resize(chords);
    d.resize(chords);
    for (size_t k = 0; k < chords; ++k) {
      const dvec3 c = K(k + 1) - K(k);
      d[k] = glm::length(c);
      u[k] = d[k] > 0 ? c / d[k] : dvec3(0);
    }
    const bool cyclic = closed && mc >= 3;
    for (size_t k = 0; k < mc; ++k) {
      dvec3 t, fallback;
      double w;  // the weights' sum: |t| <= w
      if (cyclic) {
        const size_t kp = (k + mc - 1) % mc;
        t = d[k] * u[kp] + d[kp] * u[k];
        fallback = u[k];
        w = d[k] + d[kp];
      } else if (mc == 2) {
        t = u[0];
        fallback = u[0];
        w = 1;
      } else if (k == 0) {
        t = (2 * d[0] + d[1]) * u[0] - d[0] * u[1];
        fallback = u[0];
        w = 3 * d[0] + d[1];
      } else if (k == mc - 1) {
        const size_t a = k - 1, b = k - 2;
        t = (2 * d[a] + d[b]) * u[a] - d[a] * u[b];
        fallback = u[a];
        w = 3 * d[a] + d[b];
      } else {
        t = d[k] * u[k - 1] + d[k - 1] * u[k];
        fallback = u[k];
        w = d[k] + d[k - 1];
      }
      // t is a combination of unit chords weighted by chord lengths: it is (nearly)
      // zero only where the path turns back on itself.
      dvec3 tu = unit_or_zero(t);
      if (!(glm::length(t) > 1e-9 * w)) {
        ++cusps;
        tu = fallback;
      }
      key_t[k] = tu;
    }
    if (wrap_dup) key_t[m - 1] = key_t[0];
  }
  if (cusps > 0)
    out.warnings.push_back("the path reverses direction at " + std::to_string(cusps) +
                           " samples (cusps): the tangent there follows the next segment");

  // Tangents per sample: given (normalised) where usable, else the key's estimate.
  std::vector<dvec3>& t = w.t;
  t.resize(n);
  size_t zero_given = 0;
  for (size_t i = 0; i < n; ++i) {
    t[i] = key_t[key_of[i]];
    if (!tangents.empty()) {
      const dvec3 g = unit_or_zero(tangents[i]);
      if (glm::dot(g, g) > 0.5) t[i] = g;
      else ++zero_given;
    }
  }
  if (zero_given > 0)
    out.warnings.push_back(std::to_string(zero_given) +
                           " given tangents are zero: the estimated tangent is used there");

  // Frenet normal at sample i: the derivative of the tangent, estimated like the
  // tangent itself (the parabola through the neighbouring keys' tangents, by chord
  // length), made normal to t_i. False where the curvature vanishes.
  auto frenet_normal = [&](size_t i, dvec3& nrm) {
    if (mc < 2) return false;
    const size_t k = key_of[i] % mc;  // a wrapped duplicate is key 0
    auto T = [&](size_t kk) { return t[keys[kk % mc]]; };
    dvec3 kv;
    if ((closed && mc >= 3) || (k > 0 && k + 1 < mc)) {
      const size_t kp = (k + mc - 1) % mc, kn = (k + 1) % mc;
      const double d0 = d[kp], d1 = d[k];
      kv = (d1 / d0) * (t[i] - T(kp)) + (d0 / d1) * (T(kn) - t[i]);
    } else if (mc == 2) {
      kv = T(1) - T(0);
    } else if (k == 0) {
      const double d0 = d[0], d1 = d[1];
      kv = ((2 * d0 + d1) / d0) * (T(1) - t[i]) - (d0 / d1) * (T(2) - T(1));
    } else {
      const size_t a = k - 1, b = k - 2;
      const double d0 = d[a], d1 = d[b];
      kv = ((2 * d0 + d1) / d0) * (t[i] - T(a)) - (d0 / d1) * (T(a) - T(b));
    }
    const dvec3 kp = kv - glm::dot(kv, t[i]) * t[i];
    const double l = glm::length(kp);
    if (!(l > kCurvatureEps)) return false;
    nrm = kp / l;
    return true;
  };
  auto carry = [&](size_t from, size_t to, const dvec3& r) {
    return reflect_step(path[from], path[to], t[from], t[to], r, eps2);
  };

  // The first sample with curvature, and its Frenet normal.
  size_t c = n;
  dvec3 nc{0};
  for (size_t i = 0; i < n; ++i)
    if (frenet_normal(i, nc)) {
      c = i;
      break;
    }

  if (!minimize_torsion) {
    if (c == n) {
      dvec3 r = least_aligned_normal(t[0]);
      out.frames[0] = make_frame(t[0], r);
      for (size_t i = 1; i < n; ++i) {
        r = carry(i - 1, i, r);
        out.frames[i] = make_frame(t[i], r);
      }
      return;
    }
    out.frames[c] = make_frame(t[c], nc);
    dvec3 r = nc, fn;
    if (closed) {
      for (size_t j = 1; j < n; ++j) {
        const size_t i = (c + j) % n, prev = (i + n - 1) % n;
        r = frenet_normal(i, fn) ? fn : carry(prev, i, r);
        out.frames[i] = make_frame(t[i], r);
      }
    } else {
      for (size_t i = c + 1; i < n; ++i) {
        r = frenet_normal(i, fn) ? fn : carry(i - 1, i, r);
        out.frames[i] = make_frame(t[i], r);
      }
      r = nc;
      for (size_t i = c; i-- > 0;) {
        r = carry(i + 1, i, r);
        out.frames[i] = make_frame(t[i], r);
      }
    }
    return;
  }

  // Rotation-minimising frames. The first: the Frenet-like frame of sample 0 (the first
  // curved sample's normal carried back to it), or the axis fallback on a straight path.
  dvec3 r;
  if (c == n) {
    r = least_aligned_normal(t[0]);
  } else {
    r = nc;
    for (size_t i = c; i-- > 0;) r = carry(i + 1, i, r);
  }
  out.frames[0] = make_frame(t[0], r);
  for (size_t i = 1; i < n; ++i) {
    r = reflect_step(path[i - 1], path[i], t[i - 1], t[i], r, eps2, i % 8 == 0 || i + 1 == n);
    out.frames[i] = make_frame(t[i], r);
  }
  if (closed) {
    const dvec3 r_end = carry(n - 1, 0, r);
    const SweepFrame& f0 = out.frames[0];
    out.closing_angle = std::atan2(glm::dot(glm::cross(f0.n, r_end), f0.t), glm::dot(f0.n, r_end)) *
                        (180 / std::numbers::pi);
  }
}

}  // namespace slv::algo
