#include "scene/node.h"

#include "scene/scene.h"

namespace slv::scene {

void GeometryNode::collect_slots(SlotTable& t) {
  t.add(&common.solid);
  t.add(&common.surface);
  t.add(&common.shading);
  t.add(&common.lod);
  for (Slot& s : common.texture) t.add(&s);
}

bool RefreshContext::refresh(GeometryNode& node) {
  if (node.refreshed_frame == frame_) return true;
  if (node.refreshing) {
    report_cycle(node);
    return false;
  }
  if (depth_ >= kMaxInstanceDepth) {
    report_too_deep(node);
    return false;
  }
  node.refreshing = true;
  ++depth_;
  node.refresh(*this);
  --depth_;
  node.refreshing = false;
  node.refreshed_frame = frame_;
  return true;
}

void RefreshContext::report_too_deep(const Node& node) {
  if (diags_.once("instance-depth"))  // one chain that deep makes many such cuts: say it once
    diags_.error(node.loc(), node.keyword() + " " + node.id() + ": instanced more than " +
                                 std::to_string(kMaxInstanceDepth) +
                                 " levels deep (instances of instances ...); it is left out there");
}

void RefreshContext::report_cycle(const Node& node) {
  if (diags_.once("cycle:" + node.id()))
    diags_.error(node.loc(), node.keyword() + " " + node.id() +
                                 ": instances itself (a cycle in the scene graph); "
                                 "the cycle is cut here");
}

}  // namespace slv::scene
