// The Voronoi diagram as the dual of a Delaunay triangulation (quad-edge Rot: one
// Voronoi vertex per triangle, one Voronoi edge per Delaunay edge), clipped to a box
// around the sites so unbounded cells become polygons that can be filled.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "geom/predicates.h"
#include "quadedge/mesh.h"

namespace slv::algo {

struct VoronoiEdge {
  glm::dvec2 a, b;          // the clipped segment
  uint32_t site_left = 0;   // the two sites it separates (mesh vertex ids): the
  uint32_t site_right = 0;  // Delaunay edge's origin and destination
};

struct VoronoiDiagram {
  glm::dvec2 box_min{0, 0}, box_max{0, 0};  // the clipping box
  std::vector<glm::dvec2> vertices;          // circumcentres, one per Delaunay facet
  std::vector<std::array<uint32_t, 3>> vertex_sites;  // the facet's three sites
  std::vector<VoronoiEdge> edges;            // inside the box
  // Per mesh vertex: its cell clipped to the box, counter-clockwise; empty for a
  // merged duplicate (a vertex without edges, unless it is the only site).
  std::vector<std::vector<glm::dvec2>> cells;
};

// `dt` is a triangulation from delaunay() (facets = triangles, outer face a hole).
// The box is the sites' bounding box grown by `margin` times its larger side (or by
// `margin` when all sites coincide). Exact accuracy computes the circumcentres
// exactly before rounding.
VoronoiDiagram voronoi_from_delaunay(const qe::Mesh& dt, geom::Accuracy acc,
                                     double margin = 0.1);

}  // namespace slv::algo
