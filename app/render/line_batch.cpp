#include "render/line_batch.h"

namespace slv::render {

void LineBatch::release() {
  if (glDeleteBuffers && vbo_) glDeleteBuffers(1, &vbo_);
  if (glDeleteVertexArrays && vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = vbo_ = 0;
  capacity_ = 0;
}

void LineBatch::draw(const std::vector<glm::vec3>& points, GLenum mode) {
  size_t n = points.size();
  if (mode == GL_LINES) n &= ~size_t{1};  // an odd trailing point has no partner
  if (n == 0) return;
  if (!vao_) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  GLsizeiptr bytes = static_cast<GLsizeiptr>(n * sizeof(glm::vec3));
  if (n > capacity_) {
    glBufferData(GL_ARRAY_BUFFER, bytes, points.data(), GL_STREAM_DRAW);
    capacity_ = n;
  } else {
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, points.data());
  }
  glDrawArrays(mode, 0, static_cast<GLsizei>(n));
  glBindVertexArray(0);
}

std::vector<glm::vec3> box_edges(const glm::vec3& lo, const glm::vec3& hi) {
  auto corner = [&](int i) {
    return glm::vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  };
  std::vector<glm::vec3> out;
  out.reserve(24);
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(i & bit)) {  // each edge once: from the corner with the bit clear
        out.push_back(corner(i));
        out.push_back(corner(i | bit));
      }
  return out;
}

}  // namespace slv::render
