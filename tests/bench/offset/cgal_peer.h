#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

// Number of intersecting triangle pairs by CGAL::Polygon_mesh_processing.
size_t cgal_intersecting_triangle_pairs(const std::vector<glm::dvec3>& points,
                                        const std::vector<uint32_t>& triangles);
