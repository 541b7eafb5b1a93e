// The ImGui overlay headless (OSMesa): it draws its panel over the rendered scene and
// nowhere else, its checkboxes edit the RenderToggles, its Screenshot button reports,
// and hiding it leaves the scene's pixels untouched.
#include <gtest/gtest.h>

#include <glad/gl.h>

#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>

#include "context/glfw_window.h"
#include "context/headless_context.h"
#include "context/read_pixels.h"
#include "overlay/overlay.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "test_meshes.h"

namespace slv::golden {
namespace {

constexpr int W = 640, H = 480;

class OverlayHeadless : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string err;
    ctx = context::create_headless_context(context::HeadlessBackend::OSMesa, W, H, &err);
    ASSERT_NE(ctx, nullptr) << err;
    ASSERT_TRUE(renderer.init(&err)) << err;
    ASSERT_TRUE(overlay.init(nullptr, &err)) << err;
    cube = make_cube(1);
    scene::View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.3f, true);
    v.lights = {ambient(0.3f), directional({-0.3f, -0.5f, -1})};
    scene::DrawItem it;
    it.mesh = &cube;
    it.model = glm::rotate(glm::mat4(1.0f), 0.6f, glm::vec3(0, 1, 0));
    it.material.color = {0.9f, 0.5f, 0.2f};
    it.material.ks = 0.3f;
    it.material.exponent = 20.0f;
    v.items = {it};
    window.background = {0.2f, 0.4f, 0.6f};
    window.views = {v};
    model.tree = {{"gRoot", "group gRoot", 0}, {"iCube", "instance iCube", 1}, {"oCube", "object oCube", 2}};
    model.selected = "oCube";
    model.fields = {{"lod", "SLF_FULL", false, "", true},
                    {"translate", "(0 0 0)", true, "{expr sin($SLF_TIME)}", false}};
    model.stats = {{"oCube", "object", 24, 36, 12, 0, 1, 3, 0.1, 0.05}};
    model.diagnostics = {"demo.slf:3:7: warning: unused surface sRed"};
    model.toggles = &toggles;
  }
  void TearDown() override {
    overlay.shutdown();
    renderer.release();
  }
  render::Image frame(bool with_overlay = true) {
    renderer.draw(window, {}, W, H, toggles);
    if (with_overlay) {
      overlay.begin_frame(W, H, 1.0f / 60.0f);
      overlay.build(model);
      overlay.end_frame();
    }
    glFinish();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return render::Image{W, H, context::read_rgba(W, H)};
  }
  // Press and release the left button over a recorded widget.
  void click(const std::string& label) {
    float r[4];
    ASSERT_TRUE(overlay.widget_rect(label, r)) << label;
    // The widget must be on screen (inside the panel), or the click means nothing.
    ASSERT_GE(r[0], 0.0f);
    ASSERT_LE(r[3], static_cast<float>(H)) << label << " is below the window";
    float x = 0.5f * (r[0] + r[2]), y = 0.5f * (r[1] + r[3]);
    overlay.set_mouse(x, y, false);
    frame();
    overlay.set_mouse(x, y, true);
    frame();
    overlay.set_mouse(x, y, false);
  }

  std::unique_ptr<context::HeadlessContext> ctx;
  render::Renderer renderer;
  overlay::Overlay overlay;
  scene::MeshBuffers cube;
  scene::WindowFrame window;
  render::RenderToggles toggles;
  overlay::OverlayModel model;
};

size_t differing(const render::Image& a, const render::Image& b, int x0, int y0, int x1, int y1) {
  size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c)
        if (a.rgba[(static_cast<size_t>(y) * W + x) * 4 + c] != b.rgba[(static_cast<size_t>(y) * W + x) * 4 + c]) {
          ++n;
          break;
        }
  return n;
}

TEST_F(OverlayHeadless, DrawsItsPanelAndNothingElse) {
  render::Image plain = frame(false);
  render::Image with = frame();
  if (std::getenv("SLV_OVERLAY_PNG")) render::write_png(std::getenv("SLV_OVERLAY_PNG"), with, nullptr);
  // The panel (8, 8)-(448, 472) is drawn over the scene; right of it nothing changed.
  EXPECT_GT(differing(plain, with, 8, 8, 448, 472), size_t(440 * 464 / 2));
  EXPECT_EQ(differing(plain, with, 460, 0, W, H), 0u);
  overlay.visible = false;
  render::Image hidden = frame();
  EXPECT_EQ(differing(plain, hidden, 0, 0, W, H), 0u);
}

TEST_F(OverlayHeadless, CheckboxEditsTogglesAndButtonReports) {
  frame();  // first frame lays the widgets out
  ASSERT_FALSE(toggles.wireframe);
  click("Wireframe overlay");
  frame();
  EXPECT_TRUE(toggles.wireframe);
  EXPECT_TRUE(overlay.wants_mouse());  // the mouse is over the panel
  EXPECT_FALSE(model.screenshot_requested);
  // A button fires on release: press, then the releasing frame reports it, and the
  // next build() clears the request again.
  click("Screenshot");
  frame();
  EXPECT_TRUE(model.screenshot_requested);
  frame();
  EXPECT_FALSE(model.screenshot_requested);
}

// The same overlay through ImGui's GLFW backend in a real window (under xvfb-run).
TEST(OverlayWindow, DrawsInAWindow) {
  std::string why;
  if (!context::glfw_available(&why)) GTEST_SKIP() << why;
  context::WindowOptions opt;
  opt.width = W;
  opt.height = H;
  opt.visible = false;
  auto win = context::GlfwWindow::create(opt, &why);
  ASSERT_NE(win, nullptr) << why;
  render::Renderer renderer;
  ASSERT_TRUE(renderer.init(&why)) << why;
  overlay::Overlay ov;
  ASSERT_TRUE(ov.init(win->handle(), &why)) << why;
  scene::WindowFrame wf;
  wf.background = {0.2f, 0.4f, 0.6f};
  render::RenderToggles toggles;
  overlay::OverlayModel model;
  model.toggles = &toggles;
  model.diagnostics = {"a.slf:1:1: error: example"};
  int fw = 0, fh = 0;
  win->framebuffer_size(&fw, &fh);
  ASSERT_EQ(fw, W);
  ASSERT_EQ(fh, H);
  renderer.draw(wf, {}, fw, fh, toggles);
  glFinish();
  render::Image plain{fw, fh, context::read_rgba(fw, fh)};
  for (int i = 0; i < 2; ++i) {  // the second frame has the layout settled
    context::poll_window_events();
    renderer.draw(wf, {}, fw, fh, toggles);
    ov.begin_frame(fw, fh, 1.0f / 60.0f);
    ov.build(model);
    ov.end_frame();
  }
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  render::Image with{fw, fh, context::read_rgba(fw, fh)};
  EXPECT_GT(differing(plain, with, 8, 8, 448, fh - 8), size_t(440 * (fh - 16) / 2));
  EXPECT_EQ(differing(plain, with, 460, 0, fw, fh), 0u);
  float r[4];
  EXPECT_TRUE(ov.widget_rect("Screenshot", r));
  ov.shutdown();
  renderer.release();
}

}  // namespace
}  // namespace slv::golden
