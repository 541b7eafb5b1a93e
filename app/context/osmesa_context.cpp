// OSMesa: Mesa's software context rendering into client memory (llvmpipe). It has a
// default framebuffer (our buffer), so nothing else needs binding.
#include <glad/gl.h>  // before osmesa.h, which would pull in the system GL/gl.h
#include <GL/osmesa.h>

#include <vector>

#include "context/gl_loader.h"
#include "context/headless_context.h"

namespace slv::context {
namespace {

class OSMesaContextImpl final : public HeadlessContext {
 public:
  ~OSMesaContextImpl() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }

  bool init(int width, int height, std::string* error) {
    // Core 3.3, NOT forward-compatible (design.md 6); OSMesa answers with 4.5 core.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) {
      if (error) *error = "OSMesa: could not create a 3.3 core context";
      return false;
    }
    if (!resize(width, height, error)) return false;
    if (!load_gl(GlLoader::OSMesa)) {
      if (error) *error = "OSMesa: glad could not load OpenGL";
      return false;
    }
    return true;
  }

  bool make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      return false;
    // glad's pointers are process-wide; another kind of context may have replaced them.
    return load_gl(GlLoader::OSMesa);
  }

  bool resize(int width, int height, std::string* error) override {
    buffer_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
    width_ = width;
    height_ = height;
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      if (error) *error = "OSMesa: OSMesaMakeCurrent failed";
      return false;
    }
    // OSMesa's buffer is bottom-up like GL's window coordinates; read_rgba() flips.
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    return true;
  }

  HeadlessBackend backend() const override { return HeadlessBackend::OSMesa; }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<HeadlessContext> create_osmesa_context(int width, int height, std::string* error) {
  auto c = std::make_unique<OSMesaContextImpl>();
  if (!c->init(width, height, error)) return nullptr;
  return c;
}

}  // namespace slv::context
