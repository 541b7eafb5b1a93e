// RGBA8 PNG files through libpng: screenshots and golden images.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace slv::render {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, rows top-down
  bool empty() const { return width <= 0 || height <= 0; }
};

// false and a reason in *error (cannot open, libpng error, size mismatch).
bool write_png(const std::string& path, const Image& img, std::string* error);
// Any PNG (palette, grey, 16-bit, with or without alpha) is converted to RGBA8.
bool read_png(const std::string& path, Image* img, std::string* error);

}  // namespace slv::render
