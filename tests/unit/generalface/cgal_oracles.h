// CGAL oracles for the generalface tests (and the CDT benchmark peer):
// Constrained_Delaunay_triangulation_2 with domain marking by flood fill, and
// Segment_Delaunay_graph_2 for the Voronoi vertices. CGAL stays in the one .cpp.
#pragma once

#include <array>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

namespace gft {

struct CgalCdtResult {
  std::set<std::array<std::pair<double, double>, 3>> triangles;  // sorted coordinates
  size_t inside = 0;                                            // triangles in the domain
};

// points: all contour vertices; edges: index pairs (the contour edges). Bulk insertion
// (insert_constraints), then nesting levels by flood fill across constrained edges.
// keep_triangles = false only counts (for timing).
CgalCdtResult cgal_cdt(const std::vector<glm::dvec2>& points,
                       const std::vector<std::pair<size_t, size_t>>& edges, bool keep_triangles = true);

// CGAL's Segment_Delaunay_graph_2 of the same segments: the Voronoi vertices (the
// primal points of its finite faces), in any order, duplicates included.
std::vector<glm::dvec2> cgal_sdg_voronoi_vertices(const std::vector<glm::dvec2>& points,
                                                  const std::vector<std::pair<size_t, size_t>>& edges);

}  // namespace gft
