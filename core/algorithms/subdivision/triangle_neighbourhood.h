// Neighbourhood queries of triangle levels shared by the interpolating schemes:
// the vertex opposite an edge, butterfly wings (with the reflection rule where the
// wing's triangle is missing), and the ordered one-ring of a vertex.
#pragma once

#include <vector>

#include "algorithms/subdivision/level.h"
#include "algorithms/subdivision/stencil_table.h"

namespace slv::algo::subdiv {

// The corner of triangle f not on edge e.
uint32_t opposite_vertex(const Level& p, uint32_t f, uint32_t e);

// The 8-point butterfly stencil of interior edge e with tension w (1/2, 2w, -w):
// a wing whose triangle is missing (a boundary) is replaced by its reflection
// (OpenMesh's rule), so weights still sum to 1 and planar stays planar.
void butterfly_eight_point(const Level& p, uint32_t e, double w, RowWriter& out);
// Adds weight * the vertex across edge `side` of triangle f (the far corner of the
// other triangle on `side`), or, on a boundary, its reflection x + y - o.
void add_wing(const Level& p, uint32_t f, uint32_t side, double weight, RowWriter& out);

// The neighbours of v in rotational order starting at `first` (either direction), and
// whether the ring is closed (v is interior). Needs incidence.
bool ordered_ring(const Level& p, uint32_t v, uint32_t first, std::vector<uint32_t>& ring);

}  // namespace slv::algo::subdiv
