// The control mesh (a qe::Mesh) as level 0: facets as vertex loops (holes are not
// facets), sharpness read from the mesh, boundary edges made infinitely sharp, and the
// boundary-interpolation mode applied. Triangle-only schemes fan-triangulate larger
// facets here.
#pragma once

#include <string>
#include <vector>

#include "algorithms/subdivision/level.h"
#include "algorithms/subdivision/subdivision.h"

namespace slv::algo::subdiv {

struct ControlLevelReport {
  size_t triangulated_facets = 0;  // non-triangles split for a triangle-only scheme
  size_t unpaired_edges = 0;       // half-edges the mesh did not pair (should be 0)
  size_t broken_faces = 0;         // face loops that did not close (skipped)
  bool topology_reused = false;    // (the in-place form) level's pairing and incidence kept
};

Level control_level(const qe::Mesh& mesh, BoundaryInterpolation boundary, bool triangulate,
                    ControlLevelReport& report);
// The same into `level`, which keeps its edge pairing and vertex incidence when its face
// loops are the mesh's (report.topology_reused): a rebuild for another scheme, level
// count or sharpness on an unchanged control topology skips pairing its edges again.
// `level` is a default Level or an earlier result of control_level.
void control_level(const qe::Mesh& mesh, BoundaryInterpolation boundary, bool triangulate,
                   ControlLevelReport& report, Level& level);

}  // namespace slv::algo::subdiv
