#include <cstdio>

#include "context/headless_context.h"
#include "context/read_pixels.h"
#include "main/display.h"
#include "render/png_io.h"
#include "render/renderer.h"

namespace slv::app {

namespace {

class HeadlessDisplay : public Display {
 public:
  HeadlessDisplay(std::unique_ptr<context::HeadlessContext> ctx, int w, int h)
      : ctx_(std::move(ctx)), fixed_w_(w), fixed_h_(h) {}
  ~HeadlessDisplay() override {
    if (ctx_ && ctx_->make_current()) renderer_.release();
  }

  bool init(std::string* error) { return renderer_.init(error); }

  bool draw_window(const scene::WindowFrame& w, const scene::Frame& f, std::string* error) {
    int width = fixed_w_ > 0 ? fixed_w_ : w.width_hint;
    int height = fixed_h_ > 0 ? fixed_h_ : w.height_hint;
    if (width != ctx_->width() || height != ctx_->height())
      if (!ctx_->resize(width, height, error)) return false;
    renderer_.draw(w, f, width, height, toggles_);
    return true;
  }

  render::RenderToggles& render_toggles() override { return toggles_; }

  bool draw(const scene::Frame& f, std::string* error) override {
    for (const scene::WindowFrame& w : f.windows)
      if (!draw_window(w, f, error)) return false;
    return true;
  }

  bool screenshot(const scene::Frame& f, const std::string& path, std::string* error) override {
    if (f.windows.empty()) {
      *error = "the scene has no window to take a screenshot of";
      return false;
    }
    if (!draw_window(f.windows.front(), f, error)) return false;
    render::Image img;
    img.width = ctx_->width();
    img.height = ctx_->height();
    img.rgba = context::read_rgba(img.width, img.height);
    return render::write_png(path, img, error);
  }

 private:
  std::unique_ptr<context::HeadlessContext> ctx_;
  render::Renderer renderer_;
  render::RenderToggles toggles_;
  int fixed_w_, fixed_h_;
};

}  // namespace

std::unique_ptr<Display> make_headless_display(const std::string& backend, int width, int height,
                                               bool verbose, std::string* error) {
  auto b = context::parse_backend(backend);
  if (!b) {
    *error = "unknown GL backend '" + backend + "'";
    return nullptr;
  }
  auto ctx = context::create_headless_context(*b, width > 0 ? width : 800, height > 0 ? height : 600, error);
  if (!ctx) return nullptr;
  if (verbose) std::fprintf(stderr, "slideview: headless %s: %s\n", context::backend_name(*b), ctx->renderer_string().c_str());
  auto d = std::make_unique<HeadlessDisplay>(std::move(ctx), width, height);
  if (!d->init(error)) return nullptr;
  return d;
}

}  // namespace slv::app
