// The last refined level as a qe::Mesh, written directly from the level's arrays: the
// level already knows every edge and both of its faces, so the quad-edge records follow
// without the builder's pairing, orientation and repair passes (the builder is the
// fallback for levels it would have to repair, e.g. faces dropped by
// BoundaryInterpolation::None).
#pragma once

#include <string>
#include <vector>

#include "nodes/subdivision/level.h"
#include "quadedge/mesh.h"

namespace slv::nodes::subdiv {

// Replaces `out`. Positions are sized (zero); the caller runs the tables into them.
// Returns the builder's vertex_source (copies of split vertices) when it fell back to
// the builder, else empty; a repair summary goes to `warning` (empty if none).
std::vector<uint32_t> level_to_mesh(const Level& level, qe::Mesh& out, std::string& warning);

}  // namespace slv::nodes::subdiv
