// The control mesh (a qe::Mesh) as level 0: facets as vertex loops (holes are not
// facets), sharpness read from the mesh, boundary edges made infinitely sharp, and the
// boundary-interpolation mode applied. Triangle-only schemes fan-triangulate larger
// facets here.
#pragma once

#include <string>
#include <vector>

#include "nodes/subdivision/level.h"
#include "nodes/subdivision/subdivision.h"

namespace slv::nodes::subdiv {

struct ControlLevelReport {
  size_t triangulated_facets = 0;  // non-triangles split for a triangle-only scheme
  size_t unpaired_edges = 0;       // half-edges the mesh did not pair (should be 0)
  size_t broken_faces = 0;         // face loops that did not close (skipped)
};

Level control_level(const qe::Mesh& mesh, BoundaryInterpolation boundary, bool triangulate,
                    ControlLevelReport& report);

}  // namespace slv::nodes::subdiv
