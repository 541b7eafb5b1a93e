// `render viewport camera-path root-path [light path ...] [tcltag t] endrender`
// (spec 3.14): what one view of a window shows. Paths name a top-level node, then
// instance ids down the hierarchy (a.b.c).
#pragma once

#include <string>
#include <vector>

#include "scene/node.h"
#include "scene/path.h"

namespace slv::scene {

class ViewportNode;

class RenderNode : public Node {
 public:
  RenderNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  std::string viewport_id;
  const ViewportNode* viewport = nullptr;
  Path camera, root;
  std::vector<Path> lights;
  std::string tcltag;
  bool resolved_ok = false;
};

}  // namespace slv::scene
