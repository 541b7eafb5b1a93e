// `face id ( point ... ) [surface s] [shading f] [lod f] endface` (spec 3.3): a polygon
// over shared points, which objects collect.
#pragma once

#include <string>
#include <vector>

#include "scene/node.h"

namespace slv::scene {

class PointNode;
class SurfaceNode;

class FaceNode : public Node {
 public:
  FaceNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  std::vector<std::string> point_ids;
  std::vector<const PointNode*> points;  // resolved; nullptr where unresolved
  const SurfaceNode* surface = nullptr;
};

}  // namespace slv::scene
