#include "scene/nodes/dual.h"

#include "algorithms/container/dual.h"

namespace slv::scene {

void DualNode::rebuild_result(RefreshContext&) { algo::dual_mesh(control(), dual_); }

bool DualNode::update_result(RefreshContext&) {
  // Dual vertices sit at facet centroids: recompute them (same topology).
  qe::Mesh fresh;
  algo::dual_mesh(control(), fresh);
  if (fresh.vertex_count() != dual_.vertex_count()) {
    dual_ = std::move(fresh);
    return true;
  }
  dual_.position = fresh.position;
  return false;
}

}  // namespace slv::scene
