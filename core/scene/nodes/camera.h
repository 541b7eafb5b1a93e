// `camera id [projection SLF_PARALLEL|SLF_PERSPECTIVE] [frustum (xmin ymin zmin)
// (xmax ymax zmax)] endcamera` (spec 3.8): instanced into the scene like geometry; the
// frame builder reads its fields.
#pragma once

#include <span>

#include "scene/node.h"

namespace slv::scene {

class CameraNode : public Node {
 public:
  CameraNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Camera, st, d) {}
  slf::Projection projection() const { return fields_.flag<slf::Projection>("projection"); }
  std::span<const Slot> frustum() const { return fields_.slots("frustum"); }  // xmin ymin zmin xmax ymax zmax
};

}  // namespace slv::scene
