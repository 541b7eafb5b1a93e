// The last refined level as a qe::Mesh, written directly from the level's arrays: the
// level already knows every edge and both of its faces, so the quad-edge records follow
// without the builder's pairing, orientation and repair passes (the builder is the
// fallback for levels it would have to repair, e.g. faces dropped by
// BoundaryInterpolation::None).
#pragma once

#include <string>
#include <vector>

#include "algorithms/subdivision/level.h"
#include "quadedge/mesh.h"

namespace slv::algo::subdiv {

// Replaces `out`. Positions are sized (zero); the caller runs the tables into them.
// Returns the builder's vertex_source (copies of split vertices) when it fell back to
// the builder, else empty; a repair summary goes to `warning` (empty if none).
// face_surface: one surface per face of the level (face_origin.h), carried to the
// facet made from that face; empty = every facet inherits (-1).
std::vector<uint32_t> level_to_mesh(const Level& level, qe::Mesh& out, std::string& warning,
                                    const std::vector<int32_t>& face_surface = {});

// The hole face of the boundary loop whose quarter-edge s has the hole on its left:
// added, and set as the left face of every quarter-edge of the loop, unless s already
// has a left face (the loop was closed from another of its vertices). Onext and the
// origins of the loop must be written. Shared by level_to_mesh and primal_child_mesh.
void close_boundary_loop(qe::Mesh& out, qe::QEdge s);

}  // namespace slv::algo::subdiv
