#include "scene/nodes/mirror.h"

#include "algorithms/container/mirror.h"

namespace slv::scene {

void MirrorNode::rebuild_result(RefreshContext&) { algo::mirror_mesh(control(), mirrored_); }

bool MirrorNode::update_result(RefreshContext&) {
  mirrored_.position = control().position;  // mirroring keeps every vertex where it is
  return false;
}

}  // namespace slv::scene
