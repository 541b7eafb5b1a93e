// The two refiners whose topology is not a primal split: Doo-Sabin (dual) and
// Kobbelt's sqrt(3) (face points plus edge flips). Each writes the child level and one
// table row per child vertex. The parent needs incidence (build_incidence).
#pragma once

#include "algorithms/subdivision/level.h"
#include "algorithms/subdivision/stencil_table.h"

namespace slv::algo::subdiv {

// Doo and Sabin 1978 with Chaikin's rule along sharp and boundary curves
// (refine_doo_sabin.cpp explains the corner images).
void refine_doo_sabin(const Level& parent, Level& child, StencilTable& table);

// Kobbelt 2000. Sharp and boundary edges are not flipped and their vertices keep
// their place (refine_sqrt3.cpp).
void refine_sqrt3(const Level& parent, Level& child, StencilTable& table);

}  // namespace slv::algo::subdiv
