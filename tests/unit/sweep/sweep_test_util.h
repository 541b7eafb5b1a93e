// Paths, sections and mesh measures shared by the sweep tests.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "algorithms/sweep/sweep.h"
#include "quadedge/mesh.h"
#include "quadedge/traverse.h"

namespace slv::test {

inline constexpr double kPi = std::numbers::pi;

struct Path {
  std::vector<glm::dvec3> p, t;  // samples and exact tangents
};

// A helix (a cos u, a sin u, b u), u in [0, 2 pi turns], n samples; `uneven` moves
// the samples off the uniform spacing (the steps vary by a factor of about 3).
inline double helix_u(size_t i, size_t n, double turns, bool uneven) {
  double s = double(i) / double(n - 1);
  if (uneven) s += 0.5 / (6 * kPi) * std::sin(6 * kPi * s);  // ds from 0.5 to 1.5
  return 2 * kPi * turns * s;
}
inline Path helix(size_t n, double turns = 2, double a = 1, double b = 0.3, bool uneven = false) {
  Path h;
  for (size_t i = 0; i < n; ++i) {
    const double u = helix_u(i, n, turns, uneven);
    h.p.push_back({a * std::cos(u), a * std::sin(u), b * u});
    h.t.push_back({-a * std::sin(u), a * std::cos(u), b});
  }
  return h;
}

// A trefoil knot, closed (the first sample is not repeated).
inline Path trefoil(size_t n) {
  Path k;
  for (size_t i = 0; i < n; ++i) {
    const double u = 2 * kPi * double(i) / double(n);
    k.p.push_back({std::sin(u) + 2 * std::sin(2 * u), std::cos(u) - 2 * std::cos(2 * u), -std::sin(3 * u)});
    k.t.push_back({std::cos(u) + 4 * std::cos(2 * u), -std::sin(u) + 4 * std::sin(2 * u), -3 * std::cos(3 * u)});
  }
  return k;
}

// A circle of radius R in z = 0, closed, n samples.
inline Path ring(size_t n, double R = 1) {
  Path c;
  for (size_t i = 0; i < n; ++i) {
    const double u = 2 * kPi * double(i) / double(n);
    c.p.push_back({R * std::cos(u), R * std::sin(u), 0});
    c.t.push_back({-std::sin(u), std::cos(u), 0});
  }
  return c;
}

// The arc of radius R in z = 0 from angle 0 to `angle`, open.
inline Path arc(size_t n, double R, double angle) {
  Path c;
  for (size_t i = 0; i < n; ++i) {
    const double u = angle * double(i) / double(n - 1);
    c.p.push_back({R * std::cos(u), R * std::sin(u), 0});
    c.t.push_back({-std::sin(u), std::cos(u), 0});
  }
  return c;
}

// Signed volume enclosed by the facets (divergence theorem, facets fanned): positive
// for a closed surface whose facets face outward.
inline double signed_volume(const qe::Mesh& m) {
  double v = 0;
  for (qe::Index f = 0; f < m.face_count(); ++f) {
    if (m.is_hole(f)) continue;
    std::vector<glm::dvec3> c;
    for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(f))) c.push_back(m.position[m.org(e)]);
    for (size_t k = 1; k + 1 < c.size(); ++k) v += glm::dot(c[0], glm::cross(c[k], c[k + 1]));
  }
  return v / 6;
}

// Newell normal of each soup facet.
inline glm::dvec3 facet_normal(const std::vector<glm::dvec3>& pos, const uint32_t* vs, size_t n) {
  glm::dvec3 nn(0);
  for (size_t k = 0; k < n; ++k) nn += glm::cross(pos[vs[k]], pos[vs[(k + 1) % n]]);
  return nn;
}

inline bool all_finite(const std::vector<glm::dvec3>& v) {
  for (const auto& p : v)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

inline bool has_message(const std::vector<std::string>& msgs, const std::string& part) {
  for (const auto& m : msgs)
    if (m.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace slv::test
