// `viewport id window [origin (x y)] [size (w h)] endviewport` (spec 3.13): a part of a
// window, in window fractions.
#pragma once

#include <string>

#include "scene/node.h"

namespace slv::scene {

class WindowNode;

class ViewportNode : public Node {
 public:
  ViewportNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  const FieldValues& fields() const { return fields_; }
  std::string window_id;
  const WindowNode* window = nullptr;
};

}  // namespace slv::scene
