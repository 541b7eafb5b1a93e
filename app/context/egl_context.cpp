// EGL surfaceless: no window system and no pbuffer; the context has no default
// framebuffer, so we render into our own FBO (RGBA8 + depth/stencil renderbuffers),
// bound for drawing and reading whenever the context is made current. This is the
// backend that keeps working where Mesa no longer ships OSMesa.
#include <glad/gl.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>

#include "context/gl_loader.h"
#include "context/headless_context.h"

namespace slv::context {
namespace {

bool has_extension(const char* list, const char* ext) {
  if (!list) return false;
  size_t n = std::strlen(ext);
  for (const char* p = list; (p = std::strstr(p, ext)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

std::string egl_error(const char* what) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "EGL: %s failed (0x%04x)", what, eglGetError());
  return buf;
}

class EglContextImpl final : public HeadlessContext {
 public:
  ~EglContextImpl() override {
    if (display_ != EGL_NO_DISPLAY) {
      if (context_ != EGL_NO_CONTEXT) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
        release_fbo();
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
      }
      eglTerminate(display_);
    }
  }

  bool init(int width, int height, std::string* error) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
      if (error) *error = "EGL: EGL_MESA_platform_surfaceless is not available";
      return false;
    }
    display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA,
                                     reinterpret_cast<void*>(EGL_DEFAULT_DISPLAY), nullptr);
    if (display_ == EGL_NO_DISPLAY) {
      if (error) *error = egl_error("eglGetPlatformDisplay(surfaceless)");
      return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      if (error) *error = egl_error("eglInitialize");
      display_ = EGL_NO_DISPLAY;
      return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      if (error) *error = egl_error("eglBindAPI(OpenGL)");
      return false;
    }
    // No surface will ever exist, so no config is needed where the driver allows
    // that; otherwise any GL-capable config (SURFACE_TYPE 0: eglChooseConfig's
    // default would be EGL_WINDOW_BIT, which a surfaceless display has none of).
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
      const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0,
                                       EGL_NONE};
      EGLint count = 0;
      if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) {
        if (error) *error = egl_error("eglChooseConfig");
        return false;
      }
    }
    // Core 3.3 and not forward-compatible, as for OSMesa.
    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, ctx_attribs);
    if (context_ == EGL_NO_CONTEXT) {
      if (error) *error = egl_error("eglCreateContext(3.3 core)");
      return false;
    }
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      if (error) *error = egl_error("eglMakeCurrent(surfaceless)");
      return false;
    }
    if (!load_gl(GlLoader::Egl)) {
      if (error) *error = "EGL: glad could not load OpenGL";
      return false;
    }
    return resize(width, height, error);
  }

  bool make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return false;
    if (!load_gl(GlLoader::Egl)) return false;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    return true;
  }

  bool resize(int width, int height, std::string* error) override {
    release_fbo();
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &color_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      if (error) *error = "EGL: the offscreen framebuffer is incomplete";
      return false;
    }
    width_ = width;
    height_ = height;
    return true;
  }

  HeadlessBackend backend() const override { return HeadlessBackend::Egl; }

 private:
  void release_fbo() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    fbo_ = color_ = depth_ = 0;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace

std::unique_ptr<HeadlessContext> create_egl_context(int width, int height, std::string* error) {
  auto c = std::make_unique<EglContextImpl>();
  if (!c->init(width, height, error)) return nullptr;
  return c;
}

}  // namespace slv::context
