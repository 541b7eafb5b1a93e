// `mirror id [drawcontrols f] [mergeepsilon e] instance ... endmirror` (seed, "mirror";
// spec 11.3): the merged instances with every facet (and so every normal) reversed
// (algorithms/container/mirror.h).
#pragma once

#include "scene/container_node.h"

namespace slv::scene {

class MirrorNode : public ContainerNode {
 public:
  MirrorNode(const slf::Statement& st, Diagnostics& d) : ContainerNode(NodeKind::Mirror, st, d) {}

 protected:
  bool needs_closed() const override { return false; }
  void rebuild_result(RefreshContext& ctx) override;
  bool update_result(RefreshContext& ctx) override;
  const qe::Mesh* result_mesh() const override { return &mirrored_; }

 private:
  qe::Mesh mirrored_;
};

}  // namespace slv::scene
