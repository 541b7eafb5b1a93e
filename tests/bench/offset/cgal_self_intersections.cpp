// The benchmark peer: CGAL's self-intersection report on the same triangles.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <vector>

#include "cgal_peer.h"

size_t cgal_intersecting_triangle_pairs(const std::vector<glm::dvec3>& points,
                                        const std::vector<uint32_t>& triangles) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  v.reserve(points.size());
  for (const auto& p : points) v.push_back(m.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (size_t i = 0; i + 2 < triangles.size(); i += 3)
    m.add_face(v[triangles[i]], v[triangles[i + 1]], v[triangles[i + 2]]);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  return pairs.size();
}
