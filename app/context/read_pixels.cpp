#include "context/read_pixels.h"

#include <glad/gl.h>

#include <algorithm>
#include <cstring>

namespace slv::context {

std::vector<uint8_t> read_rgba(int w, int h) {
  if (w <= 0 || h <= 0) return {};
  const size_t row = static_cast<size_t>(w) * 4;
  std::vector<uint8_t> px(row * static_cast<size_t>(h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    uint8_t* a = px.data() + row * static_cast<size_t>(y);
    uint8_t* b = px.data() + row * static_cast<size_t>(h - 1 - y);
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  return px;
}

}  // namespace slv::context
