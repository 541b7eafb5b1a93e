// `light id [type f] [color (r g b)] [deaddistance d] [falloff f] [angularfalloff a]
// [angle deg] endlight` (spec 3.9, 11.5): instanced like geometry; the frame builder
// reads its fields.
#pragma once

#include "scene/node.h"

namespace slv::scene {

class LightNode : public Node {
 public:
  LightNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Light, st, d) {}
  slf::LightType type() const { return fields_.flag<slf::LightType>("type"); }
  const FieldValues& fields() const { return fields_; }
};

}  // namespace slv::scene
