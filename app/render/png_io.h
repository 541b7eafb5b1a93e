// RGBA8 PNG files through libpng: screenshots and golden images.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/image.h"

namespace slv::render {

using Image = io::Image;  // RGBA8, rows top-down

// false and a reason in *error (cannot open, libpng error, size mismatch).
bool write_png(const std::string& path, const Image& img, std::string* error);
// Any PNG (palette, grey, 16-bit, with or without alpha) is converted to RGBA8.
bool read_png(const std::string& path, Image* img, std::string* error);

}  // namespace slv::render
