// Voronoi diagrams drawn by graphics hardware (Hoff et al., "Fast computation of
// generalized Voronoi diagrams using graphics hardware", SIGGRAPH 1999): one surface
// per site, coloured by site, and the depth test keeps the nearest site's surface.
//
//   CONES   a cone per site, apex at the site: height z = -distance to the site
//   PLANES  the plane tangent to the paraboloid z = x^2 + y^2 above the site:
//           z = 2 s.p - |s|^2 = |p|^2 - |p - s|^2, so for a fixed p the largest value
//           belongs to the nearest s
// In both the HIGHEST surface at a point belongs to the nearest site: draw seen from
// +z (orthographic, looking down) with depth test keeping the largest z. Coordinates
// are relative to the box centre (so float positions keep their precision); add
// `origin` back when placing the geometry.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace slv::algo {

struct SiteSurfaces {
  glm::dvec2 origin{0, 0};           // positions are relative to this point
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> colors;     // per vertex: the colour of its site
  std::vector<uint32_t> triangles;   // 3 indices per triangle, counter-clockwise from +z
};

// A distinct, well-spread colour per site index (golden-ratio hue steps).
glm::vec3 site_color(uint32_t site);

// `sites` should be distinct (pass the representatives of delaunay()); the surfaces
// cover the box [box_min, box_max]. `segments` is the cone's rim resolution (>= 3).
SiteSurfaces voronoi_cones(const std::vector<glm::dvec2>& sites, glm::dvec2 box_min,
                           glm::dvec2 box_max, int segments = 64);
SiteSurfaces voronoi_planes(const std::vector<glm::dvec2>& sites, glm::dvec2 box_min,
                            glm::dvec2 box_max);

}  // namespace slv::algo
