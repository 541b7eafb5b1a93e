// The `texture` field of a parametric node (spec 3.4): where in texture space the unit
// square of the node's own (u, v) domain goes. Primitives and sweeps make (u, v) in
// [0, 1]^2 (their docs say which way each runs); the corners A = (0,0), B = (1,0),
// C = (1,1), D = (0,1) map to the field's four coordinates, bilinearly between.
// Written with two coordinates it gives A and C (the spec's "A,C or A,B,C,D"): an
// axis-aligned rectangle, B = (C.u, A.v), D = (A.u, C.v). The default is the identity.
#pragma once

#include <glm/vec3.hpp>

namespace slv::geom {

struct TextureDomain {
  glm::dvec3 a{0.0, 0.0, 0.0}, b{1.0, 0.0, 0.0}, c{1.0, 1.0, 0.0}, d{0.0, 1.0, 0.0};

  static TextureDomain rectangle(const glm::dvec3& lo, const glm::dvec3& hi) {
    return {lo, glm::dvec3(hi.x, lo.y, lo.z), hi, glm::dvec3(lo.x, hi.y, hi.z)};
  }
  glm::dvec3 map(double u, double v) const {
    return (1.0 - u) * (1.0 - v) * a + u * (1.0 - v) * b + u * v * c + (1.0 - u) * v * d;
  }
  bool operator==(const TextureDomain&) const = default;
};

}  // namespace slv::geom
