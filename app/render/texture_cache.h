// GPU copies of the surfaces' texture bitmaps, keyed by the pixels' address (the
// scene shares one io::Image per file, scene/texture_images.h). Each entry holds its
// image, so an address cannot be reused while it is cached. Uploaded once, with
// mipmaps, repeating (coordinates outside [0, 1] tile), v = 0 at the image's bottom; entries not used for
// `max_idle_frames` frames are freed.
#pragma once

#include <glad/gl.h>

#include <cstdint>
#include <memory>
#include <unordered_map>

#include "io/image.h"

namespace slv::render {

class TextureCache {
 public:
  ~TextureCache();
  // The texture of `img`, uploaded on first use, marked used in `frame`.
  GLuint get(const std::shared_ptr<const io::Image>& img, uint64_t frame);
  void collect(uint64_t frame, uint64_t max_idle_frames);
  void clear();
  size_t size() const { return entries_.size(); }
  uint64_t uploads() const { return uploads_; }

 private:
  struct Entry {
    std::shared_ptr<const io::Image> image;
    GLuint id = 0;
    uint64_t last_used = 0;
  };
  std::unordered_map<const io::Image*, Entry> entries_;
  uint64_t uploads_ = 0;
};

}  // namespace slv::render
