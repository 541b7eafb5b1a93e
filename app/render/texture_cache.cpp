#include "render/texture_cache.h"

#include <algorithm>
#include <vector>

namespace slv::render {

TextureCache::~TextureCache() { clear(); }

void TextureCache::clear() {
  if (glDeleteTextures)  // (GL already gone: nothing to free)
    for (auto& [key, e] : entries_) glDeleteTextures(1, &e.id);
  entries_.clear();
}

GLuint TextureCache::get(const std::shared_ptr<const io::Image>& img, uint64_t frame) {
  if (!img || img->empty()) return 0;
  auto [it, fresh] = entries_.try_emplace(img.get());
  Entry& e = it->second;
  e.last_used = frame;
  if (!fresh) return e.id;
  e.image = img;
  glGenTextures(1, &e.id);
  glBindTexture(GL_TEXTURE_2D, e.id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // The bottom row first, so that texture coordinate v = 0 is the image's bottom edge
  // and v = 1 its top (OpenGL's and OBJ's convention): a picture mapped onto a sphere's
  // domain (v from the south pole up) or a cylinder's (v up the axis) stands upright.
  const size_t row = static_cast<size_t>(img->width) * 4;
  std::vector<uint8_t> flipped(img->rgba.size());
  for (int y = 0; y < img->height; ++y)
    std::copy_n(img->rgba.data() + static_cast<size_t>(img->height - 1 - y) * row, row, flipped.data() + y * row);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img->width, img->height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               flipped.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  ++uploads_;
  return e.id;
}

void TextureCache::collect(uint64_t frame, uint64_t max_idle_frames) {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (frame - it->second.last_used > max_idle_frames) {
      glDeleteTextures(1, &it->second.id);
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace slv::render
