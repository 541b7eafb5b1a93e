// `controlpoint id point P [scale (sx sy sz)] [rotate (rx ry rz)] [crosssection C]
// endcontrolpoint` (spec 3.18): a point of a curve's control list that also carries
// what a sweep does to its cross-section there (docs/nodes-sweep.md, "Controlpoints"):
// scale (sx, sy; sz has no effect on a planar section), rotate (degrees about the
// section's x, y and z) and its own crosssection, which the sweep blends towards its
// neighbours'. A data node: not drawn, not instanceable; a curve takes its point's
// position. An unknown crosssection is an error here, at its field.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "scene/node.h"

namespace slv::scene {

class CrossSectionNode;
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
  // The crosssection it names; nullptr when it names none or an unknown one.
  const CrossSectionNode* crosssection() const { return section_; }

 private:
  const PointNode* point_ = nullptr;
  const CrossSectionNode* section_ = nullptr;
};

}  // namespace slv::scene
