#include "scene/nodes/controlpoint.h"

#include "scene/nodes/crosssection.h"
#include "scene/nodes/point.h"
#include "scene/scene.h"

namespace slv::scene {

namespace {
glm::dvec3 triple_of(std::span<const Slot> v) {
  return v.size() >= 3 ? glm::dvec3(v[0].number, v[1].number, v[2].number) : glm::dvec3(0.0);
}
}  // namespace

ControlPointNode::ControlPointNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::ControlPoint, st, d) {}

void ControlPointNode::resolve(Scene& s, Diagnostics& d) {
  const std::string p = fields_.word("point");
  point_ = p.empty() ? nullptr : s.find_point(p);
  if (p.empty()) d.error_once(loc(), "controlpoint " + id() + ": has no point");
  else if (!point_) d.error_once(loc(), "controlpoint " + id() + ": unknown point '" + p + "'");
  const std::string c = crosssection_id();
  section_ = c.empty() ? nullptr : static_cast<const CrossSectionNode*>(s.find("crosssection", c));
  if (!c.empty() && !section_) {
    std::span<const Slot> f = fields_.slots("crosssection");
    d.error_once(f.empty() ? loc() : f[0].source.loc, "controlpoint " + id() + ": unknown crosssection '" + c + "'");
  }
}

glm::dvec3 ControlPointNode::position() const { return point_ ? point_->position() : glm::dvec3(0.0); }
uint64_t ControlPointNode::position_version() const { return point_ ? point_->version() : 0; }
glm::dvec3 ControlPointNode::scale() const { return triple_of(fields_.slots("scale")); }
glm::dvec3 ControlPointNode::rotate() const { return triple_of(fields_.slots("rotate")); }

}  // namespace slv::scene
