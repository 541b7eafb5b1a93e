#include "context/headless_context.h"

#include <glad/gl.h>

namespace slv::context {

std::optional<HeadlessBackend> parse_backend(std::string_view name) {
  if (name == "osmesa") return HeadlessBackend::OSMesa;
  if (name == "egl") return HeadlessBackend::Egl;
  return std::nullopt;
}

const char* backend_name(HeadlessBackend b) {
  return b == HeadlessBackend::Egl ? "egl" : "osmesa";
}

std::string HeadlessContext::renderer_string() const {
  const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + ", OpenGL " + (v ? v : "?");
}

std::unique_ptr<HeadlessContext> create_headless_context(HeadlessBackend backend, int width,
                                                         int height, std::string* error) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    if (error) *error = "framebuffer size " + std::to_string(width) + "x" +
                        std::to_string(height) + " is out of range (1..16384)";
    return nullptr;
  }
  return backend == HeadlessBackend::Egl ? create_egl_context(width, height, error)
                                         : create_osmesa_context(width, height, error);
}

}  // namespace slv::context
