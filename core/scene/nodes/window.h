// `window id [background (r g b)] [origin (x y)] [size (w h)] [resize f] [ratio f]
// endwindow` (spec 3.12): where views are drawn; the frame builder reads its fields.
#pragma once

#include "scene/node.h"

namespace slv::scene {

class WindowNode : public Node {
 public:
  WindowNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Window, st, d) {}
  const FieldValues& fields() const { return fields_; }
};

}  // namespace slv::scene
