#include "scene/nodes/surface.h"

namespace slv::scene {

SurfaceNode::SurfaceNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Surface, st, d) {}

Material SurfaceNode::material() const {
  std::span<const Slot> color = fields_.slots("color"), refl = fields_.slots("reflectivity");
  Material m;
  m.color = glm::vec3(color[0].number, color[1].number, color[2].number);
  m.ka = static_cast<float>(refl[0].number);
  m.kd = static_cast<float>(refl[1].number);
  m.ks = static_cast<float>(refl[2].number);
  m.exponent = static_cast<float>(fields_.scalar("exponent").number);
  m.metallic = static_cast<float>(fields_.scalar("metallic").number);
  return m;
}

}  // namespace slv::scene
