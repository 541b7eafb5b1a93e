#include "io/png_write.h"

#include <stb_image_write.h>

namespace slv::io {

std::string encode_png(const Image& img) {
  if (img.empty() || img.rgba.size() != static_cast<size_t>(img.width) * img.height * 4) return {};
  std::string out;
  auto append = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &out, img.width, img.height, 4, img.rgba.data(), img.width * 4)) return {};
  return out;
}

}  // namespace slv::io
