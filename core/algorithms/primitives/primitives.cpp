// The primitives as surfaces of revolution (primitives.h).
#include "algorithms/primitives/primitives.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/vec3.hpp>

namespace slv::algo {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

int clamp_slices(int n, int lo, const char* field, std::vector<std::string>& warnings) {
  if (n < lo) {
    warnings.push_back(std::string(field) + " " + std::to_string(n) + " is below " + std::to_string(lo) +
                       "; using " + std::to_string(lo));
    return lo;
  }
  if (n > kMaxPrimitiveSlices) {
    warnings.push_back(std::string(field) + " " + std::to_string(n) + " is above " +
                       std::to_string(kMaxPrimitiveSlices) + "; using " + std::to_string(kMaxPrimitiveSlices));
    return kMaxPrimitiveSlices;
  }
  return n;
}

// A length that must not be negative. The message does not carry the value: a slider
// through negative values warns once, not once per value.
double non_negative(double v, const char* field, std::vector<std::string>& warnings) {
  if (v >= 0.0) return v;
  warnings.push_back(std::string(field) + " is negative; read as 0");
  return 0.0;
}

// The theta range and slice count: a full turn when it spans 360 degrees or more.
void sweep_theta(Revolution& r, double a, double b, int slices) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  r.topology.slices = clamp_slices(slices, 3, "thetaslices", r.warnings);
  r.topology.full_turn = hi - lo >= 360.0;
  r.theta0 = lo * kDeg;
  r.theta1 = r.topology.full_turn ? r.theta0 + 2.0 * std::numbers::pi : hi * kDeg;
}

// Appends a point on the axis (a pole: one vertex) at height z.
void add_pole(Revolution& r, double z) { r.profile.push_back({0.0, z}); }

void finish(Revolution& r, bool pole_begin, bool pole_end) {
  r.topology.profile_points = r.profile.size();
  r.topology.pole_begin = pole_begin || r.topology.cap_begin;
  r.topology.pole_end = pole_end || r.topology.cap_end;
}

double lerp(double a, double b, int j, int n) { return a + (b - a) * static_cast<double>(j) / n; }

// Vertex numbering of a revolution: profile point j starts at base[j]; a pole is one
// vertex, any other point one per column.
struct Numbering {
  const RevolutionTopology& t;
  std::vector<uint32_t> base;
  uint32_t columns = 0, count = 0;

  explicit Numbering(const RevolutionTopology& top) : t(top) {
    columns = static_cast<uint32_t>(t.full_turn ? t.slices : t.slices + 1);
    base.resize(t.profile_points);
    for (size_t j = 0; j < t.profile_points; ++j) {
      base[j] = count;
      count += is_pole(j) ? 1u : columns;
    }
  }
  bool is_pole(size_t j) const {
    return (j == 0 && t.pole_begin) || (j + 1 == t.profile_points && t.pole_end);
  }
  uint32_t at(size_t j, int column) const {
    if (is_pole(j)) return base[j];
    return base[j] + static_cast<uint32_t>(t.full_turn ? column % t.slices : column);
  }
};

}  // namespace

// ---- the shapes' profiles ----------------------------------------------------------

Revolution sphere_revolution(const SphereSpec& s) {
  Revolution r;
  const double radius = non_negative(s.radius, "radius", r.warnings);
  sweep_theta(r, s.thetamin, s.thetamax, s.thetaslices);
  const int n = clamp_slices(s.phislices, 2, "phislices", r.warnings);
  const double lo = std::clamp(std::min(s.phimin, s.phimax), -90.0, 90.0);
  const double hi = std::clamp(std::max(s.phimin, s.phimax), -90.0, 90.0);
  const bool south = lo <= -90.0, north = hi >= 90.0;
  for (int j = 0; j <= n; ++j) {
    if ((j == 0 && south) || (j == n && north)) {
      add_pole(r, j == 0 ? -radius : radius);
      continue;
    }
    const double phi = lerp(lo, hi, j, n) * kDeg;
    r.profile.push_back({radius * std::cos(phi), radius * std::sin(phi)});
  }
  finish(r, south, north);
  return r;
}

Revolution cylinder_revolution(const CylinderSpec& s) {
  Revolution r;
  const double radius = non_negative(s.radius, "radius", r.warnings);
  sweep_theta(r, s.thetamin, s.thetamax, s.thetaslices);
  const int n = clamp_slices(s.phislices, 1, "phislices", r.warnings);
  const double lo = std::min(s.zmin, s.zmax), hi = std::max(s.zmin, s.zmax);
  r.topology.cap_begin = s.begincap;
  r.topology.cap_end = s.endcap;
  if (s.begincap) add_pole(r, lo);
  for (int j = 0; j <= n; ++j) r.profile.push_back({radius, lerp(lo, hi, j, n)});
  if (s.endcap) add_pole(r, hi);
  finish(r, false, false);
  return r;
}

Revolution cone_revolution(const ConeSpec& s) {
  Revolution r;
  const double radius = non_negative(s.radius, "radius", r.warnings);
  const double height = non_negative(s.height, "height", r.warnings);
  sweep_theta(r, s.thetamin, s.thetamax, s.thetaslices);
  const int n = clamp_slices(s.phislices, 1, "phislices", r.warnings);
  // t: 0 at the base, 1 at the apex. A flat cone (height 0) ignores the z range.
  double t0 = 0.0, t1 = 1.0;
  if (height > 0.0) {
    t0 = std::clamp(std::min(s.zmin, s.zmax) / height, 0.0, 1.0);
    t1 = std::clamp(std::max(s.zmin, s.zmax) / height, 0.0, 1.0);
  }
  const bool apex = t1 >= 1.0;
  r.topology.cap_begin = s.begincap;
  r.topology.cap_end = s.endcap && !apex;
  if (r.topology.cap_begin) add_pole(r, t0 * height);
  for (int j = 0; j <= n; ++j) {
    if (j == n && apex) {
      add_pole(r, height);
      continue;
    }
    const double t = lerp(t0, t1, j, n);
    r.profile.push_back({radius * (1.0 - t), t * height});
  }
  if (r.topology.cap_end) add_pole(r, t1 * height);
  finish(r, false, apex);
  return r;
}

Revolution disk_revolution(const DiskSpec& s) {
  Revolution r;
  const double radius = non_negative(s.radius, "radius", r.warnings);
  sweep_theta(r, s.thetamin, s.thetamax, s.thetaslices);
  const int n = clamp_slices(s.phislices, 1, "phislices", r.warnings);
  // From the rim to the centre: facing +z.
  for (int j = 0; j < n; ++j) r.profile.push_back({lerp(radius, 0.0, j, n), s.height});
  add_pole(r, s.height);
  finish(r, false, true);
  return r;
}

Revolution ring_revolution(const RingSpec& s) {
  Revolution r;
  const double inner = non_negative(s.innerradius, "innerradius", r.warnings);
  const double outer = non_negative(s.outerradius, "outerradius", r.warnings);
  sweep_theta(r, s.thetamin, s.thetamax, s.thetaslices);
  const int n = clamp_slices(s.phislices, 1, "phislices", r.warnings);
  // From the outer circle to the inner one: facing +z.
  for (int j = 0; j <= n; ++j) r.profile.push_back({lerp(outer, inner, j, n), s.height});
  finish(r, false, false);
  return r;
}

Revolution torus_revolution(const TorusSpec& s) {
  Revolution r;
  const double major = non_negative(s.majorradius, "majorradius", r.warnings);
  const double minor = non_negative(s.minorradius, "minorradius", r.warnings);
  sweep_theta(r, s.thetamin, s.thetamax, s.thetaslices);
  const int n = clamp_slices(s.phislices, 3, "phislices", r.warnings);
  const double lo = std::min(s.phimin, s.phimax), hi = std::max(s.phimin, s.phimax);
  r.topology.closed = hi - lo >= 360.0;
  // Round the tube from the outer equator up over the top: the outside on the left.
  const int points = r.topology.closed ? n : n + 1;
  const double span = r.topology.closed ? 360.0 : hi - lo;
  for (int j = 0; j < points; ++j) {
    const double phi = (lo + span * j / n) * kDeg;
    r.profile.push_back({major + minor * std::cos(phi), minor * std::sin(phi)});
  }
  finish(r, false, false);
  return r;
}

// ---- the one algorithm -------------------------------------------------------------

std::vector<glm::dvec3> revolution_positions(const Revolution& r) {
  const Numbering num(r.topology);
  std::vector<glm::dvec3> out(num.count);
  const int slices = r.topology.slices;
  std::vector<double> c(num.columns), s(num.columns);
  for (uint32_t i = 0; i < num.columns; ++i) {
    const double theta = r.theta0 + (r.theta1 - r.theta0) * static_cast<double>(i) / slices;
    c[i] = std::cos(theta);
    s[i] = std::sin(theta);
  }
  for (size_t j = 0; j < r.profile.size(); ++j) {
    const glm::dvec2 p = r.profile[j];
    if (num.is_pole(j)) {
      out[num.base[j]] = {0.0, 0.0, p.y};
      continue;
    }
    for (uint32_t i = 0; i < num.columns; ++i) out[num.base[j] + i] = {p.x * c[i], p.x * s[i], p.y};
  }
  return out;
}

qe::PolygonSoup revolution_soup(const Revolution& r) {
  const RevolutionTopology& t = r.topology;
  const Numbering num(t);
  qe::PolygonSoup soup;
  soup.positions = revolution_positions(r);
  const size_t n = t.profile_points;
  const size_t bands = t.closed ? n : n - 1;
  soup.facet_start.reserve(bands * static_cast<size_t>(t.slices) + 1);
  soup.facet_vertices.reserve(4 * bands * static_cast<size_t>(t.slices));
  // The (u, v) domain: u = column / slices round the axis, v = profile point / bands.
  // A pole's vertex sits at u = 1/2; each of its corners takes the middle of its slice,
  // and the full turn's last column (u = 1) and a closed tube's last band (v = 1) are
  // seam corners of the vertices at u = 0 and v = 0 (qe::PolygonSoup::corner_texcoords).
  soup.texcoords.resize(soup.positions.size());
  const double du = 1.0 / t.slices, dv = bands > 0 ? 1.0 / static_cast<double>(bands) : 0.0;
  for (size_t j = 0; j < n; ++j) {
    if (num.is_pole(j)) {
      soup.texcoords[num.base[j]] = r.texture.map(0.5, static_cast<double>(j) * dv);
      continue;
    }
    for (uint32_t i = 0; i < num.columns; ++i)
      soup.texcoords[num.base[j] + i] = r.texture.map(i * du, static_cast<double>(j) * dv);
  }
  auto corner = [&](uint32_t vertex, double u, double v) {
    const glm::dvec3 uv = r.texture.map(u, v);
    if (soup.texcoords[vertex] != uv)
      soup.corner_texcoords.emplace_back(static_cast<uint32_t>(soup.facet_vertices.size()), uv);
    soup.facet_vertices.push_back(vertex);
  };
  soup.facet_start.push_back(0);
  for (size_t j = 0; j < bands; ++j) {
    const size_t k = (j + 1) % n;
    const bool pole_j = num.is_pole(j), pole_k = num.is_pole(k);
    if (pole_j && pole_k) continue;  // two poles with no ring between: no surface
    const double vj = static_cast<double>(j) * dv, vk = static_cast<double>(j + 1) * dv;
    for (int i = 0; i < t.slices; ++i) {
      // Counter-clockwise in (theta, profile): the outside on the left.
      const uint32_t a = num.at(j, i), b = num.at(j, i + 1), c = num.at(k, i + 1), d = num.at(k, i);
      const double u0 = i * du, u1 = (i + 1) * du, um = (i + 0.5) * du;
      if (pole_j) {  // a fan round the first pole
        corner(a, um, vj);
        corner(c, u1, vk);
        corner(d, u0, vk);
      } else if (pole_k) {  // round the last
        corner(a, u0, vj);
        corner(b, u1, vj);
        corner(c, um, vk);
      } else {
        corner(a, u0, vj);
        corner(b, u1, vj);
        corner(c, u1, vk);
        corner(d, u0, vk);
      }
      soup.facet_start.push_back(static_cast<uint32_t>(soup.facet_vertices.size()));
    }
  }
  auto rim = [&](size_t j) {
    for (int i = 0; i < t.slices; ++i) soup.edge_tags.push_back({num.at(j, i), num.at(j, i + 1), kCapRimSharpness});
  };
  if (t.cap_begin && n > 1) rim(1);
  if (t.cap_end && n > 1) rim(n - 2);
  return soup;
}

PrimitiveResult build_revolution(const Revolution& r, qe::Mesh& out) {
  PrimitiveResult res;
  res.warnings = r.warnings;
  res.topology = r.topology;
  res.report = qe::build_mesh(revolution_soup(r), out);
  if (!res.report.ok()) res.warnings.push_back("internal: the mesh needed repairs: " + res.report.summary());
  return res;
}

bool update_revolution(const Revolution& r, const RevolutionTopology& built, qe::Mesh& mesh) {
  if (!(r.topology == built)) return false;
  std::vector<glm::dvec3> p = revolution_positions(r);
  if (p.size() != mesh.vertex_count()) return false;
  mesh.position = std::move(p);
  return true;
}

PrimitiveResult sphere(const SphereSpec& s, qe::Mesh& out) { return build_revolution(sphere_revolution(s), out); }
PrimitiveResult cylinder(const CylinderSpec& s, qe::Mesh& out) {
  return build_revolution(cylinder_revolution(s), out);
}
PrimitiveResult cone(const ConeSpec& s, qe::Mesh& out) { return build_revolution(cone_revolution(s), out); }
PrimitiveResult disk(const DiskSpec& s, qe::Mesh& out) { return build_revolution(disk_revolution(s), out); }
PrimitiveResult ring(const RingSpec& s, qe::Mesh& out) { return build_revolution(ring_revolution(s), out); }
PrimitiveResult torus(const TorusSpec& s, qe::Mesh& out) { return build_revolution(torus_revolution(s), out); }

}  // namespace slv::algo
