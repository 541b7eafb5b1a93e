#include "scene/nodes/group.h"

namespace slv::scene {

GroupNode::GroupNode(const slf::Statement& st, Diagnostics& d) : GeometryNode(NodeKind::Group, st, d) {
  instances.read_children(st, keyword() + " " + id(), d);
}

void GroupNode::collect_slots(SlotTable& t) {
  GeometryNode::collect_slots(t);
  instances.collect_slots(t);
}

void GroupNode::resolve(Scene& s, Diagnostics& d) { instances.resolve(s, keyword() + " " + id(), d); }

void GroupNode::add_inputs(RefreshContext& ctx, InputSignatures&) {
  for (Instance& in : instances.items)
    if (in.target && in.target->is_geometry()) ctx.refresh(static_cast<GeometryNode&>(*in.target));
}

}  // namespace slv::scene
