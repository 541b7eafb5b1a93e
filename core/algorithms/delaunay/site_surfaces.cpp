#include "algorithms/delaunay/site_surfaces.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace slv::algo {

glm::vec3 site_color(uint32_t site) {
  const double h = std::fmod(0.1 + 0.6180339887498949 * site, 1.0) * 6.0;
  const double s = 0.65, v = 0.95;
  const int i = int(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i % 6) {
    case 0: return {float(v), float(t), float(p)};
    case 1: return {float(q), float(v), float(p)};
    case 2: return {float(p), float(v), float(t)};
    case 3: return {float(p), float(q), float(v)};
    case 4: return {float(t), float(p), float(v)};
    default: return {float(v), float(p), float(q)};
  }
}

SiteSurfaces voronoi_cones(const std::vector<glm::dvec2>& sites, glm::dvec2 box_min,
                           glm::dvec2 box_max, int segments) {
  SiteSurfaces s;
  s.origin = (box_min + box_max) * 0.5;
  segments = std::max(segments, 3);
  // The rim must lie outside the box seen from any site inside it; the polygonal rim
  // is inscribed in the circle, so grow the radius by 1/cos(pi/segments).
  const double r = glm::length(box_max - box_min) / std::cos(3.14159265358979 / segments);
  for (uint32_t i = 0; i < sites.size(); ++i) {
    const glm::vec3 col = site_color(i);
    const glm::dvec2 c = sites[i] - s.origin;
    const uint32_t apex = uint32_t(s.positions.size());
    s.positions.push_back({float(c.x), float(c.y), 0.0f});
    s.colors.push_back(col);
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * 3.14159265358979 * k / segments;
      s.positions.push_back({float(c.x + r * std::cos(a)), float(c.y + r * std::sin(a)), float(-r)});
      s.colors.push_back(col);
    }
    for (int k = 0; k < segments; ++k) {
      s.triangles.insert(s.triangles.end(),
                         {apex, apex + 1 + uint32_t(k), apex + 1 + uint32_t((k + 1) % segments)});
    }
  }
  return s;
}

SiteSurfaces voronoi_planes(const std::vector<glm::dvec2>& sites, glm::dvec2 box_min,
                            glm::dvec2 box_max) {
  SiteSurfaces s;
  s.origin = (box_min + box_max) * 0.5;
  const glm::dvec2 corners[4] = {box_min - s.origin, glm::dvec2{box_max.x, box_min.y} - s.origin,
                                 box_max - s.origin, glm::dvec2{box_min.x, box_max.y} - s.origin};
  for (uint32_t i = 0; i < sites.size(); ++i) {
    const glm::vec3 col = site_color(i);
    const glm::dvec2 c = sites[i] - s.origin;
    const uint32_t base = uint32_t(s.positions.size());
    for (const auto& p : corners) {
      const double z = 2 * glm::dot(c, p) - glm::dot(c, c);
      s.positions.push_back({float(p.x), float(p.y), float(z)});
      s.colors.push_back(col);
    }
    s.triangles.insert(s.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return s;
}

}  // namespace slv::algo
