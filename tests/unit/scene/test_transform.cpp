#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "scene/transform.h"

using namespace slv::scene;

namespace {
glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }
TransformOp op(TransformOp::Kind k, std::vector<double> v) {
  TransformOp o;
  o.kind = k;
  for (double x : v) o.v.push_back(make_number_slot(x));
  return o;
}
void expect_near(glm::dvec3 a, glm::dvec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}
}  // namespace

TEST(Transform, AppliedInWrittenOrder) {
  // `translate(-1.1 0 0) scale(0.1 0.1 0.1)`: the object ends up at x = -0.11 (spec 3.8).
  std::vector<TransformOp> ops = {op(TransformOp::Kind::Translate, {-1.1, 0, 0}),
                                  op(TransformOp::Kind::Scale, {0.1, 0.1, 0.1})};
  expect_near(apply(compose(ops), {0, 0, 0}), {-0.11, 0, 0});
  // The other order: scale first, then translate.
  std::vector<TransformOp> rev = {ops[1], ops[0]};
  expect_near(apply(compose(rev), {0, 0, 0}), {-1.1, 0, 0});
}

TEST(Transform, RotateIsRightHandedDegrees) {
  glm::dmat4 r = rotate_matrix({0, 0, 1}, 90);
  expect_near(apply(r, {1, 0, 0}), {0, 1, 0});
  expect_near(apply(rotate_matrix({1, 0, 0}, 90), {0, 1, 0}), {0, 0, 1});
  expect_near(apply(rotate_matrix({0, 1, 0}, 90), {0, 0, 1}), {1, 0, 0});
  // Unnormalised axes are normalised; a zero axis is the identity, not NaN.
  expect_near(apply(rotate_matrix({0, 0, 5}, 180), {1, 0, 0}), {-1, 0, 0});
  expect_near(apply(rotate_matrix({0, 0, 0}, 45), {1, 2, 3}), {1, 2, 3});
}

TEST(Transform, RotateThenTranslateVsTranslateThenRotate) {
  std::vector<TransformOp> a = {op(TransformOp::Kind::Rotate, {0, 0, 1, 90}),
                                op(TransformOp::Kind::Translate, {1, 0, 0})};
  expect_near(apply(compose(a), {1, 0, 0}), {1, 1, 0});
  std::vector<TransformOp> b = {a[1], a[0]};
  expect_near(apply(compose(b), {1, 0, 0}), {0, 2, 0});
}

TEST(Transform, LookAtPlacesEntityAtEyeLookingAlongMinusZ) {
  glm::dmat4 m = lookat_matrix({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  expect_near(apply(m, {0, 0, 0}), {0, 0, 5});
  // The local -z axis points from eye to target.
  glm::dvec3 fwd = glm::dvec3(m * glm::dvec4(0, 0, -1, 0));
  expect_near(fwd, {0, 0, -1});
  glm::dmat4 l = lookat_matrix({0, 0, 0}, {-1, -1, -1}, {0, 1, 0});
  glm::dvec3 dir = glm::dvec3(l * glm::dvec4(0, 0, -1, 0));
  expect_near(dir, glm::normalize(glm::dvec3(-1, -1, -1)));
  glm::dvec3 up = glm::dvec3(l * glm::dvec4(0, 1, 0, 0));
  EXPECT_GT(up.y, 0.0);
  EXPECT_NEAR(glm::dot(up, dir), 0.0, 1e-12);
}

TEST(Transform, LookAtDegenerateInputStaysFinite) {
  glm::dmat4 same = lookat_matrix({1, 1, 1}, {1, 1, 1}, {0, 1, 0});
  glm::dmat4 parallel = lookat_matrix({0, 0, 0}, {0, 5, 0}, {0, 1, 0});
  for (const glm::dmat4& m : {same, parallel})
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(m[c][r]));
  EXPECT_NEAR(glm::determinant(parallel), 1.0, 1e-12);
}
