// `dual id [drawcontrols f] [mergeepsilon e] instance ... enddual` (seed, "dual";
// spec 11.3): vertices and facets of the merged instances exchanged, facet centroids
// becoming vertices (algorithms/container/dual.h).
#pragma once

#include "scene/container_node.h"

namespace slv::scene {

class DualNode : public ContainerNode {
 public:
  DualNode(const slf::Statement& st, Diagnostics& d) : ContainerNode(NodeKind::Dual, st, d) {}

 protected:
  void rebuild_result(RefreshContext& ctx) override;
  bool update_result(RefreshContext& ctx) override;
  const qe::Mesh* result_mesh() const override { return &dual_; }

 private:
  qe::Mesh dual_;
};

}  // namespace slv::scene
