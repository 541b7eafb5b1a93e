// CDT by Delaunay triangulation of the contour points followed by constraint insertion.
// The starting triangulation is the terrain node's algorithm chosen by `type`, or a
// built-in incremental one (walking point location, Lawson flips, in a bounding
// triangle) for the y-monotone path's fallbacks; each contour edge is then
// forced in by flipping the edges that cross it while their quadrilateral is convex
// (Sloan, "A fast algorithm for generating constrained Delaunay triangulations", 1993),
// the result is made constrained Delaunay by Lawson flips, and the triangles outside the
// face are removed by a flood fill that counts the constrained edges crossed.
// Internal to slv_generalface.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "algorithms/generalface/planar_face.h"
#include "algorithms/generalface/tri2.h"

namespace slv::algo::gf {

struct InsertionStats {
  size_t flips = 0, welded = 0, split_constraints = 0;
  std::string start;  // which algorithm made the starting triangulation
  std::string note;   // why the built-in one was used instead of the terrain type's
};

// On success tri holds the inside triangles over pts / pts3 (coincident points welded,
// so they may be shorter than the face's), constraints the contour edges as inserted
// (split where a vertex lies on one).
// type 0..5: the terrain node's Delaunay algorithm of that SLF type (slv_delaunay) makes
// the starting triangulation; otherwise (or if it fails) a built-in incremental one in a
// far bounding triangle.
bool triangulate_by_insertion(const PlanarFace& face, int type, bool randomize, Tri2& tri,
                              std::vector<glm::dvec2>& pts, std::vector<glm::dvec3>& pts3,
                              std::vector<std::array<uint32_t, 2>>& constraints,
                              InsertionStats& st, std::string* error);

}  // namespace slv::algo::gf
