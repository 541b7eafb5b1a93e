// Cross-section generators (sweep.h).
#include <cmath>
#include <numbers>

#include "algorithms/sweep/sweep.h"

namespace slv::algo {

CrossSection circle_cross_section(double radius, int slices) {
  CrossSection cs;
  cs.closed = true;
  if (slices < 3) {
    cs.warnings.push_back("circle: slices " + std::to_string(slices) + " raised to 3");
    slices = 3;
  }
  cs.points.reserve(size_t(slices));
  for (int i = 0; i < slices; ++i) {
    const double a = 2 * std::numbers::pi * i / slices;
    cs.points.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return cs;
}

CrossSection star_cross_section(double inner_radius, double outer_radius, int slices) {
  CrossSection cs;
  cs.closed = true;
  if (slices < 2) {
    cs.warnings.push_back("star: slices " + std::to_string(slices) + " raised to 2");
    slices = 2;
  }
  const int n = 2 * slices;
  cs.points.reserve(size_t(n));
  for (int i = 0; i < n; ++i) {
    const double a = std::numbers::pi * i / slices;
    const double r = (i % 2 == 0) ? outer_radius : inner_radius;
    cs.points.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return cs;
}

CrossSection polyline_cross_section(std::span<const glm::dvec2> pts, double close_tolerance) {
  CrossSection cs;
  cs.points.assign(pts.begin(), pts.end());
  if (cs.points.size() >= 3) {
    const glm::dvec2 d = cs.points.back() - cs.points.front();
    if (std::sqrt(d.x * d.x + d.y * d.y) <= close_tolerance) {
      cs.points.pop_back();
      cs.closed = true;
    }
  }
  return cs;
}

CrossSection polyline_cross_section(std::span<const glm::dvec3> pts, double close_tolerance) {
  std::vector<glm::dvec2> p;
  p.reserve(pts.size());
  for (const glm::dvec3& q : pts) p.push_back({q.x, q.y});
  return polyline_cross_section(std::span<const glm::dvec2>(p), close_tolerance);
}

}  // namespace slv::algo
