// Instance transforms: translate, rotate (axis)(degrees), scale, lookat, applied to
// the instanced geometry one at a time in the order written, so the first one listed
// acts first: M = T_n * ... * T_2 * T_1 (column vectors).
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/slot.h"

namespace slv::scene {

struct TransformOp {
  enum class Kind { Translate, Rotate, Scale, LookAt };
  Kind kind = Kind::Translate;
  // Translate/Scale: v[0..2]; Rotate: axis v[0..2], angle v[3] (degrees);
  // LookAt: eye v[0..2], target v[3..5], up v[6..8].
  std::vector<Slot> v;
};

glm::dmat4 translate_matrix(const glm::dvec3& t);
glm::dmat4 scale_matrix(const glm::dvec3& s);
// Right-handed rotation by `degrees` about `axis` (a zero axis gives the identity).
glm::dmat4 rotate_matrix(const glm::dvec3& axis, double degrees);
// Places an entity at `eye` with its local -z axis pointing at `target` and +y
// towards `up` (the camera convention): the object-to-parent matrix, i.e. the
// inverse of the usual view matrix. Degenerate input (eye == target, up parallel to
// the line of sight) falls back to a valid frame instead of producing NaNs.
glm::dmat4 lookat_matrix(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up);

glm::dmat4 op_matrix(const TransformOp& op);
// The composed matrix of ops in written order.
glm::dmat4 compose(const std::vector<TransformOp>& ops);

}  // namespace slv::scene
