// Self-intersection detection for offset results (the offsets are naive: they may fold
// through themselves where height or width exceeds the local feature size).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "quadedge/mesh.h"

namespace slv::algo {

// The number of facet pairs of `mesh` that intersect anywhere other than in the
// vertices and edges they share. Facets are fan-triangulated; triangles with zero area
// are skipped. Broad phase: a uniform grid over the facets' bounding boxes; narrow
// phase: exact (filtered) triangle-triangle predicates.
size_t count_intersecting_facet_pairs(const qe::Mesh& mesh);

namespace offset_detail {

// Exact test of two non-degenerate triangles given with their vertex ids: shared ids
// mean shared vertices, and touching only there (or along a shared edge) is not an
// intersection. Implemented with CGAL's exact-predicates kernel (one translation unit).
bool triangles_intersect(const glm::dvec3 a[3], const uint32_t ia[3], const glm::dvec3 b[3],
                         const uint32_t ib[3]);

// Exact collinearity: true for a zero-area triangle.
bool triangle_degenerate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

}  // namespace offset_detail
}  // namespace slv::algo
