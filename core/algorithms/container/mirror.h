// Mirror: every facet's orientation reversed (so every normal flips), positions,
// vertex and edge attributes unchanged. On the quad-edge structure this is a change
// of orientation, not a rebuild: every vertex ring is walked the other way
// (Onext' = Oprev) and each edge's left and right faces trade places. O(E).
#pragma once

#include "quadedge/mesh.h"

namespace slv::algo {

void mirror_mesh(const qe::Mesh& in, qe::Mesh& out);

}  // namespace slv::algo
