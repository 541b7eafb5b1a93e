// Streamed line and point geometry (overlays, bounding boxes, normals): a VAO with
// one dynamic VBO, refilled per draw. Overlays are small compared with surfaces, so
// they are not cached across frames.
#pragma once

#include <glad/gl.h>

#include <vector>

#include <glm/vec3.hpp>

namespace slv::render {

class LineBatch {
 public:
  LineBatch() = default;
  ~LineBatch() { release(); }
  LineBatch(const LineBatch&) = delete;
  LineBatch& operator=(const LineBatch&) = delete;
  void release();
  // Uploads `points` and draws them as GL_LINES (pairs) or GL_POINTS with the
  // program currently in use (attribute 0 = position).
  void draw(const std::vector<glm::vec3>& points, GLenum mode);

 private:
  GLuint vao_ = 0, vbo_ = 0;
  size_t capacity_ = 0;
};

// The 12 edges of an axis-aligned box as 24 points (LOD BOUND).
std::vector<glm::vec3> box_edges(const glm::vec3& lo, const glm::vec3& hi);

}  // namespace slv::render
