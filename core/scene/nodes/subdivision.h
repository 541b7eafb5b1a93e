// `subdivision id [type f] [subdivisions n] [interpolateboundary f] [drawcontrols f]
// [mergeepsilon e] instance ... endsubdivision` (seed, "subdivision"): its instances
// merged into a control mesh and refined by one of the schemes of
// algorithms/subdivision. A moving control point runs the subdivider's per-level
// tables on the new positions; a type, level or crease change rebuilds them.
#pragma once

#include "algorithms/subdivision/subdivision.h"
#include "scene/container_node.h"

namespace slv::scene {

class SubdivisionNode : public ContainerNode {
 public:
  SubdivisionNode(const slf::Statement& st, Diagnostics& d) : ContainerNode(NodeKind::Subdivision, st, d) {}
  algo::Scheme scheme() const { return fields_.flag<algo::Scheme>("type"); }
  algo::BoundaryInterpolation boundary() const {
    return fields_.flag<algo::BoundaryInterpolation>("interpolateboundary");
  }

 protected:
  void rebuild_result(RefreshContext& ctx) override;
  bool update_result(RefreshContext&) override;
  const qe::Mesh* result_mesh() const override { return &sub_.result(); }

 private:
  algo::Subdivider sub_;
};

}  // namespace slv::scene
