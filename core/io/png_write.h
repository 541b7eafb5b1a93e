// An RGBA8 image (io/image.h) encoded as PNG in memory, through stb_image_write: the
// glTF exporter embeds surface bitmaps with it.
#pragma once

#include <string>

#include "io/image.h"

namespace slv::io {

// The PNG bytes; "" for an empty image or when encoding fails.
std::string encode_png(const Image& img);

}  // namespace slv::io
