// `group id [surface s] [shading f] [lod f] [solid f] instance ... endinstance ...
// endgroup` (spec 3.7), and `arealight` (spec 3.10), which slideview draws as a group.
// A group draws its instances through (the frame builder walks them); its refresh
// only brings the geometry it instances up to date.
#pragma once

#include "scene/instances.h"
#include "scene/node.h"

namespace slv::scene {

class GroupNode : public GeometryNode {
 public:
  GroupNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  void resolve(Scene& s, Diagnostics& d) override;
  const InstanceList* instance_list() const override { return &instances; }
  bool draws_instances() const override { return true; }
  InstanceList instances;

 protected:
  void add_inputs(RefreshContext& ctx, InputSignatures& in) override;
  void evaluate_topology(RefreshContext&) override {}
  void publish(bool) override {}
};

}  // namespace slv::scene
