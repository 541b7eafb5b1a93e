// Images as RGBA8 pixels: the surfaces' texture bitmaps (GIF, PNG, JPEG, PPM/PGM, BMP,
// TGA through stb_image), and the renderer's screenshots (app/render/png_io.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace slv::io {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, rows top-down
  bool empty() const { return width <= 0 || height <= 0; }
};

// Reads any format stb_image knows (the first frame of an animated GIF), converted to
// RGBA8. False and a reason in *error: cannot open, not an image, truncated, or
// larger than 16384 pixels on a side (a texture the GPU could not take).
bool read_image(const std::string& path, Image* img, std::string* error);

}  // namespace slv::io
