// The last level of a primal split (Catmull-Clark's quads, the 1-to-4 triangle split)
// written as a qe::Mesh straight from its parent level, without building the child
// Level first. Every child vertex, edge and face has a fixed index computed from the
// parent (the numbering of refine_primal's split), and so does every quarter-edge of
// every child face, so origins, Onext links and left faces follow in one pass over the
// parent corners: no pairing, no splicing, no hashing. This skips writing and
// re-reading the child's face, edge and sharpness arrays.
#pragma once

#include "algorithms/subdivision/level.h"
#include "algorithms/subdivision/primal_scheme.h"
#include "quadedge/mesh.h"

namespace slv::algo::subdiv {

// Replaces `out` with the child of `parent` by `split` (positions sized, not set: the
// caller runs the tables into them). The parent needs incidence (build_incidence). Returns
// false, leaving `out` unspecified, when the direct path does not apply (faces dropped
// as holes, a boundary vertex with two boundary fans, a non-triangle under the
// triangle split): the caller then splits the level and uses level_to_mesh. Reuses the
// capacity of `out`'s arrays.
bool primal_child_mesh(const Level& parent, Split split, qe::Mesh& out);

// The same in steps, for two threads: prepare() (checks and sizes; false = not
// applicable), write(part, parts) for every part (disjoint entries: parts may run at
// the same time), finish() (boundary links and holes). Positions are not touched.
class ChildMeshWriter {
 public:
  ChildMeshWriter(const Level& parent, Split split, qe::Mesh& out);
  // known_closed: the caller knows the parent has no boundary edge (a child of a closed
  // level is closed), which spares the scan for boundary corners.
  bool prepare(bool known_closed = false);
  void write(uint32_t part, uint32_t parts);
  void finish();
  uint32_t child_vertices() const { return cv_; }

 private:
  const Level& p_;
  qe::Mesh& out_;
  bool quads_;
  std::vector<uint32_t> bout_, bin_;
  uint32_t F0_ = 0, E0_ = 0, I0_ = 0, cv_ = 0, ce_ = 0, cf_ = 0;
};

}  // namespace slv::algo::subdiv
