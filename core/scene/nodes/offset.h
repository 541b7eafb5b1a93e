// `offset id [type f] [height h] [width w] [drawcontrols f] [mergeepsilon e] instance
// ... endoffset` (seed, "offset"; spec 11.3): its instances merged and thickened into
// an angular, rounded or perforated shell (algorithms/offset). height and width are
// geometry inputs: a slider on them moves positions only, unless the perforation
// pattern changes.
#pragma once

#include "algorithms/offset/offset.h"
#include "scene/container_node.h"

namespace slv::scene {

class OffsetNode : public ContainerNode {
 public:
  OffsetNode(const slf::Statement& st, Diagnostics& d) : ContainerNode(NodeKind::Offset, st, d) {}

 protected:
  bool needs_closed() const override { return false; }
  void rebuild_result(RefreshContext& ctx) override;
  bool update_result(RefreshContext& ctx) override;
  const qe::Mesh* result_mesh() const override { return &off_.result(); }

 private:
  void report(RefreshContext& ctx);
  algo::Offsetter off_;
};

}  // namespace slv::scene
