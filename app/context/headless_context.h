// Offscreen GL 3.3+ core contexts that need no X server: OSMesa (the default) and
// EGL surfaceless (`--gl egl`). After create_headless_context() the context is
// current, glad is loaded, and a framebuffer of the requested size is bound for both
// drawing and reading, so read_rgba() returns what was drawn.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace slv::context {

enum class HeadlessBackend { OSMesa, Egl };

// "osmesa" or "egl" (as on the command line); nullopt for anything else.
std::optional<HeadlessBackend> parse_backend(std::string_view name);
const char* backend_name(HeadlessBackend b);

class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;
  // Make this context current again (binding its framebuffer).
  virtual bool make_current() = 0;
  // Reallocate the framebuffer; contents are undefined afterwards.
  virtual bool resize(int width, int height, std::string* error) = 0;
  virtual HeadlessBackend backend() const = 0;
  int width() const { return width_; }
  int height() const { return height_; }
  // GL_RENDERER / GL_VERSION of the live context, for -v output and reports.
  std::string renderer_string() const;

 protected:
  int width_ = 0, height_ = 0;
};

// nullptr and a one-line reason in *error on failure (never aborts).
std::unique_ptr<HeadlessContext> create_headless_context(HeadlessBackend backend, int width,
                                                         int height, std::string* error);

// Backend implementations (osmesa_context.cpp, egl_context.cpp).
std::unique_ptr<HeadlessContext> create_osmesa_context(int width, int height, std::string* error);
std::unique_ptr<HeadlessContext> create_egl_context(int width, int height, std::string* error);

}  // namespace slv::context
