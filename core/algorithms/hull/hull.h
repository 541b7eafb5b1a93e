// The convexhull node's algorithm: the 3D convex hull of a point cloud as a closed,
// outward-oriented quad-edge mesh (randomized Quickhull, quickhull_core.h).
//
// Degenerate input is not an error: it gives the lower-dimensional hull and a warning.
//   0 points          empty mesh                        (warning)
//   1 distinct point  one vertex, no edges               (warning)
//   collinear         the two extreme points, one edge (a hole face on both sides),
//                     no facets                          (warning)
//   coplanar          the convex polygon as two facets back to back (two-sided, so
//                     it draws from both sides); V - E + F = 2 still holds (warning)
//   general           triangles, counter-clockwise seen from outside; coplanar
//                     neighbouring triangles are kept (not merged); every vertex is
//                     an extreme point (FLOAT, EXACT: flat_vertices.h)
// Non-finite coordinates are an error (empty mesh). Duplicates are harmless.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "geom/predicates.h"
#include "quadedge/mesh.h"

namespace slv::algo {

enum class HullShape { Empty, Point, Segment, Polygon, Polyhedron };

struct HullStats {
  size_t input_points = 0;
  size_t hull_vertices = 0;
  size_t facets = 0;
  size_t iterations = 0;    // points added after the initial tetrahedron
  size_t orient_tests = 0;  // orient3d calls
  bool seeded = false;      // started from the hull of the 26-direction extremes
  size_t flat_vertices_removed = 0;  // not extreme in the end (flat_vertices.h)
  double seconds = 0;
};

struct HullResult {
  bool ok = true;                     // false: an error (see errors); `out` is empty
  HullShape shape = HullShape::Empty;
  std::vector<std::string> warnings;  // degenerate input, naive inconsistency
  std::vector<std::string> errors;
  std::vector<uint32_t> vertex_input; // mesh vertex -> input point index (increasing)
  bool inconsistent = false;          // FloatNaive met contradictory signs
  HullStats stats;
};

struct HullOptions {
  uint64_t seed = 0x5eed5eedULL;  // the fixed seed of the random insertion order
};

// Replaces `out` with the hull of `pts`. Mesh vertices are the hull vertices only, in
// increasing input order (vertex_input maps them back).
HullResult convex_hull(const std::vector<glm::dvec3>& pts, geom::Accuracy acc,
                       qe::Mesh& out, const HullOptions& options = {});

}  // namespace slv::algo
