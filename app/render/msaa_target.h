// A multisampled offscreen framebuffer the renderer draws into and then resolves
// (glBlitFramebuffer) into whatever framebuffer was bound: the window's, OSMesa's
// default one, or the EGL context's FBO. This gives 4x MSAA in every context, even
// those whose own framebuffer has no samples.
#pragma once

#include <glad/gl.h>

namespace slv::render {

class MsaaTarget {
 public:
  ~MsaaTarget();
  // (Re)allocates for w x h with up to `samples` samples (clamped to GL_MAX_SAMPLES).
  // false if the driver cannot make a complete multisampled framebuffer.
  bool ensure(int w, int h, int samples);
  void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }
  // Resolves the colour into framebuffer `dst` (same size) and binds `dst`.
  void resolve_to(GLuint dst) const;
  int samples() const { return samples_; }
  bool holds(int w, int h) const { return fbo_ != 0 && w == w_ && h == h_; }
  void release();

 private:
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int w_ = 0, h_ = 0, samples_ = 0, requested_ = 0;
};

}  // namespace slv::render
