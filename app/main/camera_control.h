// Interactive camera for a render statement's view: the "crystal ball". CAD mode
// rotates the scene about its centre with a virtual trackball (Shoemake's arcball),
// the wheel zooms, right/shift drag pans; EXPLORE translates the camera; FLY moves
// along the view direction (left zooms in, right out). The state is a world-space
// transform applied in front of the scene's own view matrix, and exported to Tcl as
// SLF_<tag>__SCALE/AXIS_X/AXIS_Y/AXIS_Z/ANGLE.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace slv::app {

enum class CameraMode { Cad, Explore, Fly };

class CameraControl {
 public:
  CameraMode mode = CameraMode::Cad;
  void reset();
  void set_center(const glm::vec3& c, float radius) { center_ = c; radius_ = radius > 0 ? radius : 1.0f; }
  // `f`: keeps the rotation; moves the centre onto the view axis by `pan` (world) and
  // scales the scene about it by `scale`; drops EXPLORE/FLY travel.
  void frame(const glm::vec3& pan, float scale) {
    pan_ = pan;
    scale_ = scale;
    travel_ = glm::vec3(0.0f);
    changed_ = true;
  }

  // Mouse in window pixels (origin upper-left); size of the window.
  void press(int button, double x, double y, int w, int h, bool shift);
  void release();
  void move(double x, double y, int w, int h, const glm::mat4& view);
  void scroll(double dy);
  // The view matrix with the interaction applied.
  glm::mat4 apply(const glm::mat4& view) const;
  bool active() const { return dragging_ != 0; }

  float scale() const { return scale_; }
  glm::vec3 axis() const;
  float angle_degrees() const;
  bool changed() { bool c = changed_; changed_ = false; return c; }

 private:
  glm::vec3 arcball(double x, double y, int w, int h) const;
  glm::quat rot_{1, 0, 0, 0}, rot_start_{1, 0, 0, 0};
  glm::vec3 pan_{0.0f};        // world units, applied after rotation/scale
  glm::vec3 travel_{0.0f};     // camera-space translation (EXPLORE, FLY)
  float scale_ = 1.0f;
  glm::vec3 center_{0.0f};
  float radius_ = 1.0f;
  int dragging_ = 0;           // 0 none, 1 rotate, 2 pan, 3 fly
  glm::vec3 start_ball_{0.0f};
  double last_x_ = 0, last_y_ = 0;
  bool changed_ = false;
};

}  // namespace slv::app
