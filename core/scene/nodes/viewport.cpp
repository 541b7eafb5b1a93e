#include "scene/nodes/viewport.h"

#include "scene/scene.h"

namespace slv::scene {

ViewportNode::ViewportNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Viewport, st, d) {
  if (!st.positional.empty() && !st.positional[0].elems.empty()) window_id = st.positional[0].elems.front().text;
}

void ViewportNode::resolve(Scene& s, Diagnostics& d) {
  window = s.find_window(window_id);
  if (!window) d.error_once(loc(), "viewport " + id() + ": unknown window '" + window_id + "'");
}

}  // namespace slv::scene
