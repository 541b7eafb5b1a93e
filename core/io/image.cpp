#include "io/image.h"

#include <cstdio>
#include <cstring>
#include <memory>

#include <stb_image.h>

namespace slv::io {

bool read_image(const std::string& path, Image* img, std::string* error) {
  constexpr int kMaxSide = 16384;
  auto fail = [&](std::string why) {
    if (error) *error = std::move(why);
    return false;
  };
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return fail(std::string("cannot open: ") + std::strerror(errno));
  int w = 0, h = 0, channels = 0;
  // The size first, so a hostile header cannot make stb allocate gigabytes.
  if (!stbi_info_from_file(f.get(), &w, &h, &channels))
    return fail(std::string("not a readable image (") + stbi_failure_reason() + ")");
  if (w <= 0 || h <= 0 || w > kMaxSide || h > kMaxSide)
    return fail("image is " + std::to_string(w) + "x" + std::to_string(h) + " pixels; at most " +
                std::to_string(kMaxSide) + " on a side are read");
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load_from_file(f.get(), &w, &h, &channels, 4),
                                                   &stbi_image_free);
  if (!pixels) return fail(std::string("not a readable image (") + stbi_failure_reason() + ")");
  img->width = w;
  img->height = h;
  img->rgba.assign(pixels.get(), pixels.get() + static_cast<size_t>(w) * h * 4);
  return true;
}

}  // namespace slv::io
