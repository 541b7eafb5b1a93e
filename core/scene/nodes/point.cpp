#include "scene/nodes/point.h"

#include "scene/fields.h"

namespace slv::scene {

PointNode::PointNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Point, st, d) {
  if (!st.positional.empty()) xyz_ = make_coordinate_slots(st.positional[0].elems, "point " + st.id, d);
  if (xyz_.size() != 3 && !st.positional.empty())
    d.error_once(st.loc, "point " + st.id + ": expected 3 coordinates, found " + std::to_string(xyz_.size()));
  while (xyz_.size() < 3) xyz_.push_back(make_number_slot(0.0));
  xyz_.resize(3);
}

glm::dvec3 PointNode::texture() const { return texture_coordinate(fields_.slots("texture")); }

void PointNode::collect_slots(SlotTable& t) {
  Node::collect_slots(t);
  for (Slot& s : xyz_) t.add(&s);
}

}  // namespace slv::scene
