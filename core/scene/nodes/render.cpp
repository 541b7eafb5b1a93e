#include "scene/nodes/render.h"

#include "scene/scene.h"

namespace slv::scene {

namespace {
std::string positional_word(const slf::Statement& st, size_t i) {
  if (i < st.positional.size() && !st.positional[i].elems.empty()) return st.positional[i].elems.front().text;
  return {};
}
SourceLoc positional_loc(const slf::Statement& st, size_t i) {
  return i < st.positional.size() ? st.positional[i].loc : st.loc;
}
}  // namespace

RenderNode::RenderNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Render, st, d) {
  // `render VIEWPORT CAMERA ROOT`: the parser stores the viewport as the id.
  viewport_id = st.id.empty() ? positional_word(st, 0) : st.id;
  size_t first = st.id.empty() ? 1 : 0;
  camera = parse_path(positional_word(st, first), positional_loc(st, first));
  root = parse_path(positional_word(st, first + 1), positional_loc(st, first + 1));
  if (camera.text.empty() || root.text.empty())
    d.error_once(st.loc, "render " + viewport_id + ": expected a camera path and a root path");
  for (const std::vector<Slot>& occurrence : fields_.occurrences("light"))
    for (const Slot& s : occurrence) lights.push_back(parse_path(s.source.text, s.source.loc));
  tcltag = fields_.word("tcltag");
}

void RenderNode::resolve(Scene& s, Diagnostics& d) {
  viewport = s.find_viewport(viewport_id);
  std::string what = "render " + viewport_id;
  if (!viewport) d.error_once(loc(), what + ": unknown viewport '" + viewport_id + "'");
  bool ok = viewport != nullptr;
  ok &= s.check_path(camera, what + " camera", d);
  ok &= s.check_path(root, what + " root", d);
  for (const Path& l : lights) ok &= s.check_path(l, what + " light", d);
  resolved_ok = ok;
}

}  // namespace slv::scene
