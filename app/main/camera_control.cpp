#include "main/camera_control.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace slv::app {

void CameraControl::reset() {
  rot_ = rot_start_ = glm::quat(1, 0, 0, 0);
  pan_ = travel_ = glm::vec3(0.0f);
  scale_ = 1.0f;
  changed_ = true;
}

glm::vec3 CameraControl::arcball(double x, double y, int w, int h) const {
  float s = static_cast<float>(std::min(w, h));
  glm::vec3 p(static_cast<float>((2.0 * x - w) / s), static_cast<float>((h - 2.0 * y) / s), 0.0f);
  float d = glm::dot(glm::vec2(p), glm::vec2(p));
  if (d <= 1.0f) p.z = std::sqrt(1.0f - d);
  else p = glm::vec3(glm::vec2(p) / std::sqrt(d), 0.0f);
  return p;
}

void CameraControl::press(int button, double x, double y, int w, int h, bool shift) {
  last_x_ = x;
  last_y_ = y;
  if (mode == CameraMode::Fly) {
    dragging_ = 3;
    travel_.z += (button == 0 ? -0.05f : 0.05f) * radius_;
    changed_ = true;
    return;
  }
  if (button == 1 || shift || mode == CameraMode::Explore) {
    dragging_ = 2;
    return;
  }
  dragging_ = 1;
  start_ball_ = arcball(x, y, w, h);
  rot_start_ = rot_;
}

void CameraControl::release() { dragging_ = 0; }

void CameraControl::move(double x, double y, int w, int h, const glm::mat4& view) {
  if (dragging_ == 1) {
    glm::vec3 cur = arcball(x, y, w, h);
    glm::vec3 axis_cam = glm::cross(start_ball_, cur);
    float dot = glm::clamp(glm::dot(start_ball_, cur), -1.0f, 1.0f);
    if (glm::length(axis_cam) > 1e-6f) {
      // The drag is in camera space; rotate the scene about the same axis in world space.
      glm::vec3 axis_world = glm::normalize(glm::vec3(glm::inverse(glm::mat3(view)) * axis_cam));
      glm::quat q = glm::angleAxis(std::acos(dot) * 2.0f, axis_world);
      rot_ = glm::normalize(q * rot_start_);
      changed_ = true;
    }
  } else if (dragging_ == 2) {
    float k = 2.0f * radius_ / static_cast<float>(std::max(1, std::min(w, h)));
    glm::vec3 dcam(static_cast<float>(x - last_x_) * k, static_cast<float>(last_y_ - y) * k, 0.0f);
    if (mode == CameraMode::Explore) travel_ -= dcam;
    else pan_ += glm::vec3(glm::inverse(glm::mat3(view)) * dcam);
    changed_ = true;
  }
  last_x_ = x;
  last_y_ = y;
}

void CameraControl::scroll(double dy) {
  if (mode == CameraMode::Fly || mode == CameraMode::Explore) travel_.z -= static_cast<float>(dy) * 0.1f * radius_;
  else scale_ *= static_cast<float>(std::pow(1.1, dy));
  scale_ = glm::clamp(scale_, 1e-4f, 1e4f);
  changed_ = true;
}

glm::mat4 CameraControl::apply(const glm::mat4& view) const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), center_ + pan_) * glm::mat4_cast(rot_) *
                glm::scale(glm::mat4(1.0f), glm::vec3(scale_)) * glm::translate(glm::mat4(1.0f), -center_);
  return glm::translate(glm::mat4(1.0f), -travel_) * view * m;
}

glm::vec3 CameraControl::axis() const {
  glm::vec3 a = glm::axis(rot_);
  return glm::length(a) > 0 ? a : glm::vec3(0, 0, 1);
}

float CameraControl::angle_degrees() const { return glm::degrees(glm::angle(rot_)); }

}  // namespace slv::app
