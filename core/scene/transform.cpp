#include "scene/transform.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "slf/flags.h"

namespace slv::scene {

glm::dmat4 translate_matrix(const glm::dvec3& t) {
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

glm::dmat4 scale_matrix(const glm::dvec3& s) {
  glm::dmat4 m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

glm::dmat4 rotate_matrix(const glm::dvec3& axis, double degrees) {
  double len = glm::length(axis);
  if (!(len > 0.0) || !std::isfinite(len)) return glm::dmat4(1.0);
  glm::dvec3 a = axis / len;
  double r = degrees * slf::kPi / 180.0, c = std::cos(r), s = std::sin(r), t = 1.0 - c;
  glm::dmat4 m(1.0);
  // Rodrigues' formula; glm matrices are column-major: m[col][row].
  m[0][0] = t * a.x * a.x + c;       m[1][0] = t * a.x * a.y - s * a.z; m[2][0] = t * a.x * a.z + s * a.y;
  m[0][1] = t * a.x * a.y + s * a.z; m[1][1] = t * a.y * a.y + c;       m[2][1] = t * a.y * a.z - s * a.x;
  m[0][2] = t * a.x * a.z - s * a.y; m[1][2] = t * a.y * a.z + s * a.x; m[2][2] = t * a.z * a.z + c;
  return m;
}

glm::dmat4 lookat_matrix(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
  glm::dvec3 f = target - eye;
  if (!(glm::length(f) > 1e-300)) f = glm::dvec3(0, 0, -1);
  glm::dvec3 z = -glm::normalize(f);  // local +z points away from the target
  glm::dvec3 x = glm::cross(up, z);
  if (!(glm::length(x) > 1e-12 * glm::length(up))) {
    // up is parallel to the line of sight: pick any perpendicular.
    glm::dvec3 alt = std::abs(z.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    x = glm::cross(alt, z);
  }
  x = glm::normalize(x);
  glm::dvec3 y = glm::cross(z, x);
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(x, 0.0);
  m[1] = glm::dvec4(y, 0.0);
  m[2] = glm::dvec4(z, 0.0);
  m[3] = glm::dvec4(eye, 1.0);
  return m;
}

static glm::dvec3 vec_at(const std::vector<Slot>& v, size_t i) {
  auto get = [&](size_t k) { return k < v.size() ? v[k].number : 0.0; };
  return {get(i), get(i + 1), get(i + 2)};
}

glm::dmat4 op_matrix(const TransformOp& op) {
  switch (op.kind) {
    case TransformOp::Kind::Translate: return translate_matrix(vec_at(op.v, 0));
    case TransformOp::Kind::Scale: return scale_matrix(vec_at(op.v, 0));
    case TransformOp::Kind::Rotate:
      return rotate_matrix(vec_at(op.v, 0), op.v.size() > 3 ? op.v[3].number : 0.0);
    case TransformOp::Kind::LookAt:
      return lookat_matrix(vec_at(op.v, 0), vec_at(op.v, 3), vec_at(op.v, 6));
  }
  return glm::dmat4(1.0);
}

glm::dmat4 compose(const std::vector<TransformOp>& ops) {
  glm::dmat4 m(1.0);
  for (const TransformOp& op : ops) m = op_matrix(op) * m;
  return m;
}

}  // namespace slv::scene
