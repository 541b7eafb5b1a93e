// CGAL's Segment_Delaunay_graph_2 (the benchmark peer for the segment Voronoi).
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Segment_Delaunay_graph_2.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>
#include <glm/vec2.hpp>

namespace gfb {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Gt = CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<K, CGAL::Field_with_sqrt_tag>;
using Sdg = CGAL::Segment_Delaunay_graph_2<Gt>;

// Returns the number of finite vertices of the graph (sites), to keep the work alive.
size_t cgal_sdg(const std::vector<glm::dvec2>& points, const std::vector<std::pair<size_t, size_t>>& edges) {
  std::vector<Gt::Point_2> pts;
  pts.reserve(points.size());
  for (auto& p : points) pts.emplace_back(p.x, p.y);
  Sdg sdg;
  sdg.insert_segments(pts.begin(), pts.end(), edges.begin(), edges.end());
  return sdg.number_of_vertices();
}

}  // namespace gfb
