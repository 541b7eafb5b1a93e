// `controlpoint id point P [scale (sx sy sz)] [rotate (rx ry rz)] [crosssection C]
// endcontrolpoint` (spec 3.18): a point of a curve's control list that also carries
// what a sweep does to its cross-section there. A data node: not drawn, not
// instanceable; a curve takes its point's position. scale, rotate and crosssection are
// only stored (for the sweep).
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "scene/node.h"

namespace slv::scene {

class PointNode;

class ControlPointNode : public Node {
 public:
  ControlPointNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;

  const PointNode* point() const { return point_; }  // nullptr when unresolved
  glm::dvec3 position() const;                       // the point's; (0 0 0) without one
  // Versions of the position (the point's coordinates) and of scale/rotate.
  uint64_t position_version() const;
  uint64_t attribute_version() const { return fields_.signature(slf::Role::Geometry); }
  glm::dvec3 scale() const;
  glm::dvec3 rotate() const;  // degrees about x, y, z
  std::string crosssection_id() const { return fields_.word("crosssection"); }

 private:
  const PointNode* point_ = nullptr;
};

}  // namespace slv::scene
