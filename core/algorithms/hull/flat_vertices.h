// Removing the hull vertices that are not extreme points.
//
// Quickhull adds a point only when it is strictly outside the current hull, but on
// degenerate input (integer grids, coplanar and collinear subsets) a point that was
// extreme when it was added can end up inside a flat region of coplanar triangles, or
// in the middle of a straight hull edge, once later points are in. The mesh is still
// the exact hull, with a vertex too many; CGAL and qhull report extreme points only.
//
// On a closed convex triangulated surface a vertex v is not extreme exactly when
//   - every triangle around it is in one plane (v inside a flat facet region), or
//   - the triangles around it are in two planes, in two runs, and v lies strictly
//     between the two ring vertices where the runs meet (v inside a hull edge);
// with three planes or more it is a corner. Every test is an exact orient3d (or the
// exact collinearity of the projections), so the decision is exact. Such a vertex is
// removed and the polygon(s) its triangles covered are re-triangulated by ear clipping
// in their plane (in-plane orientation = orient3d against a point strictly inside the
// hull). Removing a vertex that is not extreme changes no other vertex's status, so
// one pass finds them all.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "geom/predicates.h"

namespace slv::algo::hull {

// tris: outward counter-clockwise triangles over indices into p, forming a closed
// surface; nbr[t][i] the triangle across tris[t][i] -> tris[t][i+1] (or 0xffffffff).
// Rewrites tris without the non-extreme vertices (nbr is then stale: rebuild it);
// returns how many were removed. Only the ends of edges between coplanar triangles
// are examined (one orient3d per edge finds them). A vertex whose star cannot be
// re-triangulated (not expected with exact signs) is kept. FLOAT_NAIVE is not
// supported (the caller skips it).
size_t remove_flat_vertices(const std::vector<glm::dvec3>& p, std::vector<std::array<uint32_t, 3>>& tris,
                            const std::vector<std::array<uint32_t, 3>>& nbr);

}  // namespace slv::algo::hull
