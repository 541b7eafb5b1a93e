#include "scene/nodes/face.h"

#include "scene/fields.h"
#include "scene/scene.h"

namespace slv::scene {

FaceNode::FaceNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Face, st, d) {
  if (!st.positional.empty()) point_ids = list_words(st.positional[0]);
}

void FaceNode::resolve(Scene& s, Diagnostics& d) {
  points.clear();
  for (const std::string& p : point_ids) {
    const PointNode* pn = s.find_point(p);
    if (!pn) d.error_once(loc(), "face " + id() + ": unknown point '" + p + "'");
    points.push_back(pn);
  }
  if (points.size() < 3)
    d.warning(loc(), "face " + id() + ": has " + std::to_string(points.size()) + " points; a face needs at least 3");
  surface = nullptr;
  const std::string surface_id = fields_.word("surface");
  if (!surface_id.empty()) {
    surface = s.find_surface(surface_id);
    if (!surface) d.error_once(loc(), "face " + id() + ": unknown surface '" + surface_id + "'");
  }
}

}  // namespace slv::scene
