// The seed's y-monotone triangulation (de Berg, van Kreveld, Overmars, Schwarzkopf,
// "Computational Geometry", ch. 3): a sweep from top to bottom classifies vertices as
// start / end / split / merge / regular and adds diagonals (status: the edges crossing
// the sweep line, ordered by x) so every piece is y-monotone; each piece is then
// triangulated by the linear stack algorithm. Internal to slv_generalface.
#pragma once

#include <vector>

#include "algorithms/generalface/planar_face.h"
#include "algorithms/generalface/tri2.h"

namespace slv::algo::gf {

struct MonotoneStats {
  size_t diagonals = 0, pieces = 0;
};

// Triangulates the prepared face (no shared vertices; interior left of every edge).
// "Above" is lexicographic (larger y, then smaller x), a symbolic rotation that makes
// horizontal edges harmless. Appends triangles to out.
MonotoneStats triangulate_monotone(const PlanarFace& face, Tri2& out);

}  // namespace slv::algo::gf
