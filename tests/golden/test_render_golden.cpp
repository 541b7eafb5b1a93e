// Renderer-level golden tests: scene::Frame objects built by hand, rendered headless
// with OSMesa (and EGL, and a GLFW window when a display exists), compared with
// tests/golden/renderer/*.png within the tolerance of golden_compare.h, plus pixel
// facts that hold whatever the goldens contain (background exact, culled faces
// absent, light model values, line widths, viewport placement).
#include <gtest/gtest.h>

#include <glad/gl.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "context/glfw_window.h"
#include "context/headless_context.h"
#include "context/read_pixels.h"
#include "golden_compare.h"
#include "render/renderer.h"
#include "test_meshes.h"

namespace slv::golden {
namespace {

using render::Image;
using scene::DrawItem;
using scene::Frame;
using scene::View;
using scene::WindowFrame;

constexpr int W = 200, H = 150;
// Exactly representable in 8 bits (51, 102, 153), so the clear colour is exact.
const glm::vec3 kBackground(0.2f, 0.4f, 0.6f);

using Px = std::array<int, 4>;
Px pixel(const Image& img, int x, int y) {
  const uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}
bool is_background(const Px& p) { return p[0] == 51 && p[1] == 102 && p[2] == 153; }
bool near(const Px& p, const glm::vec3& c, int tol) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(p[i] - static_cast<int>(std::lround(c[i] * 255.0f))) > tol) return false;
  return true;
}
std::string str(const Px& p) {
  return "(" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + ")";
}
// Pixels in [x0,x1) x [y0,y1) (top-down) that are not the background.
int count_foreground(const Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += !is_background(pixel(img, x, y));
  return n;
}

// Where a world point lands in the image (top-down pixel coordinates).
glm::ivec2 project(const View& v, const glm::vec3& p, int vx, int vy, int vw, int vh) {
  glm::vec4 c = scene::projection_matrix(v, static_cast<float>(vw) / vh) * v.view * glm::vec4(p, 1);
  glm::vec3 ndc = glm::vec3(c) / c.w;
  return {vx + static_cast<int>((ndc.x * 0.5f + 0.5f) * vw),
          vy + static_cast<int>((0.5f - ndc.y * 0.5f) * vh)};
}

WindowFrame window_with(std::vector<View> views) {
  WindowFrame w;
  w.id = "test";
  w.background = kBackground;
  w.views = std::move(views);
  return w;
}

DrawItem item(const scene::MeshBuffers& m, const glm::mat4& model, const glm::vec3& color,
              scene::Shading s = scene::Shading::Flat) {
  DrawItem it;
  it.mesh = &m;
  it.model = model;
  it.material.color = color;
  it.shading = s;
  return it;
}

glm::mat4 tilt() {
  return glm::rotate(glm::rotate(glm::mat4(1.0f), glm::radians(25.0f), glm::vec3(1, 0, 0)),
                     glm::radians(35.0f), glm::vec3(0, 1, 0));
}

class RendererGolden : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string err;
    ctx_ = context::create_headless_context(context::HeadlessBackend::OSMesa, W, H, &err).release();
    ASSERT_NE(ctx_, nullptr) << err;
    renderer_ = new render::Renderer;
    ASSERT_TRUE(renderer_->init(&err)) << err;
  }
  static void TearDownTestSuite() {
    if (renderer_) renderer_->release();
    delete renderer_;
    delete ctx_;
    renderer_ = nullptr;
    ctx_ = nullptr;
  }
  void SetUp() override {
    ASSERT_NE(ctx_, nullptr);
    ASSERT_TRUE(ctx_->make_current());
  }

  static Image render(const WindowFrame& wf, const Frame& f = {},
                      const render::RenderToggles& t = {}) {
    renderer_->draw(wf, f, W, H, t);
    glFinish();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return Image{W, H, context::read_rgba(W, H)};
  }
  static void expect_golden(const Image& img, const std::string& name) {
    GoldenCheck g = check_golden(img, std::string(SLV_GOLDEN_DIR) + "/" + name + ".png", SLV_GOLDEN_OUT);
    EXPECT_TRUE(g.ok) << g.message;
  }

  static context::HeadlessContext* ctx_;
  static render::Renderer* renderer_;
};
context::HeadlessContext* RendererGolden::ctx_ = nullptr;
render::Renderer* RendererGolden::renderer_ = nullptr;

// The flat-shaded cube: three faces in three colours, background untouched.
WindowFrame flat_cube_window(const scene::MeshBuffers& cube) {
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.3f, true);
  v.lights = {ambient(0.2f), directional({-0.4f, -0.6f, -1.0f})};
  scene::DrawItem it = item(cube, tilt(), {0.9f, 0.35f, 0.2f});
  it.material.ks = 0.0f;
  v.items = {it};
  return window_with({v});
}

TEST_F(RendererGolden, FlatCubeHasThreeFaceColours) {
  scene::MeshBuffers cube = make_cube(1);
  Image img = render(flat_cube_window(cube));
  EXPECT_TRUE(is_background(pixel(img, 0, 0))) << str(pixel(img, 0, 0));
  EXPECT_TRUE(is_background(pixel(img, W - 1, H - 1)));
  EXPECT_FALSE(is_background(pixel(img, W / 2, H / 2)));
  // Flat shading: the three most frequent foreground colours are the three visible
  // faces and cover nearly all of the cube (the rest is antialiased silhouette).
  std::map<uint32_t, int> hist;
  int fg = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      Px p = pixel(img, x, y);
      if (is_background(p)) continue;
      ++fg;
      ++hist[static_cast<uint32_t>(p[0] << 16 | p[1] << 8 | p[2])];
    }
  std::vector<int> counts;
  for (auto& [c, n] : hist) counts.push_back(n);
  std::sort(counts.rbegin(), counts.rend());
  ASSERT_GE(counts.size(), 3u);
  EXPECT_GT(fg, W * H / 10);
  EXPECT_GT(counts[0] + counts[1] + counts[2], fg * 85 / 100);
  EXPECT_GT(counts[2], fg / 20);  // a third face really is visible
  expect_golden(img, "flat_cube");
}

WindowFrame sphere_window(const scene::MeshBuffers& sphere, scene::Shading s, float ks = 0.8f) {
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.3f, true);
  v.lights = {ambient(0.1f), point_light({2, 2, 3}, 1.0f, 0.0f)};
  if (ks == 0.0f) v.lights[1] = directional({-0.5f, -0.5f, -1.0f});  // constant per facet
  scene::DrawItem it = item(sphere, glm::mat4(1.0f), {0.2f, 0.5f, 0.9f}, s);
  it.material.ks = ks;
  it.material.exponent = 40.0f;
  v.items = {it};
  return window_with({v});
}

TEST_F(RendererGolden, GouraudAndPhongSpheresAreSmoothWithHighlights) {
  scene::MeshBuffers sphere = make_sphere(2, 0.8f, 12, 18);
  Image g = render(sphere_window(sphere, scene::Shading::Gouraud));
  Image p = render(sphere_window(sphere, scene::Shading::Phong));
  // Under a directional light without specular, FLAT is one colour per facet.
  Image f = render(sphere_window(sphere, scene::Shading::Flat, 0.0f));
  Image gd = render(sphere_window(sphere, scene::Shading::Gouraud, 0.0f));
  // Share of foreground pixels identical to their right neighbour: high inside flat
  // facets, low where the colour varies continuously.
  auto same_as_neighbour = [](const Image& img) {
    int fg = 0, same = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x + 1 < img.width; ++x) {
        Px a = pixel(img, x, y), b = pixel(img, x + 1, y);
        if (is_background(a) || is_background(b)) continue;
        ++fg;
        same += a == b;
      }
    return fg ? double(same) / fg : 0.0;
  };
  auto brightest = [](const Image& img) {
    int best = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4)
      best = std::max(best, int(img.rgba[i]) + img.rgba[i + 1] + img.rgba[i + 2]);
    return best;
  };
  // Smooth shading varies continuously: far more colours than a faceted sphere.
  const double flat_same = same_as_neighbour(f), smooth_same = same_as_neighbour(gd);
  EXPECT_GT(flat_same, 0.6) << smooth_same;
  EXPECT_LT(smooth_same, flat_same - 0.3) << flat_same;
  EXPECT_LT(same_as_neighbour(p), flat_same - 0.3);
  // Per-pixel specular reaches (nearly) the white light colour.
  EXPECT_GT(brightest(p), 3 * 230);
  EXPECT_GT(compare_images(g, p).mismatched, 0u);  // the two modes really differ
  expect_golden(g, "gouraud_sphere");
  expect_golden(p, "phong_sphere");
}

TEST_F(RendererGolden, WireShadingDrawsOnlyEdges) {
  scene::MeshBuffers cube = make_cube(3);
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.3f, true);
  v.items = {item(cube, tilt(), {1.0f, 1.0f, 0.0f}, scene::Shading::Wire)};
  Image img = render(window_with({v}));
  int fg = count_foreground(img, 0, 0, W, H);
  int yellow = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) yellow += near(pixel(img, x, y), {1, 1, 0}, 4);
  EXPECT_GT(yellow, 150);      // 9 visible + 3 hidden edges (no depth hiding in wire)
  EXPECT_LT(fg, W * H / 12);   // but no filled faces
  expect_golden(img, "wire_cube");
}

TEST_F(RendererGolden, SolidCullsBackFacesHollowLightsThem) {
  scene::MeshBuffers quad = make_quad(4, 1.6f);
  // The quad faces +z; the camera looks at it from -z, so we see its back face.
  View left = look_at_view({0, 0, -3}, {0, 0, 0}, 0.4f, true);
  left.w = 0.5f;
  left.lights = {ambient(0.25f), directional({0, 0, 1})};  // shines from the camera side
  View right = left;
  right.x = 0.5f;
  const glm::vec3 color(0.2f, 0.8f, 0.4f);
  scene::DrawItem solid = item(quad, glm::mat4(1.0f), color, scene::Shading::Phong);
  solid.material.ks = 0.0f;
  scene::DrawItem hollow = solid;
  hollow.solid = false;
  left.items = {solid};
  right.items = {hollow};
  Image img = render(window_with({left, right}));
  EXPECT_EQ(count_foreground(img, 0, 0, W / 2, H), 0) << "a SOLID back face was drawn";
  // HOLLOW: the back face is lit with its flipped normal: ka*0.25*c + kd*1*c.
  Px c = pixel(img, 3 * W / 4, H / 2);
  EXPECT_TRUE(near(c, glm::min(1.25f * color, glm::vec3(1.0f)), 2))
      << str(c);
  expect_golden(img, "solid_vs_hollow");
}

TEST_F(RendererGolden, LodEdgesBoundOff) {
  scene::MeshBuffers cube = make_cube(5);
  scene::MeshBuffers sphere = make_sphere(6, 0.5f, 10, 16);
  View v = look_at_view({0, 0, 5}, {0, 0, 0}, 2.0f, false);
  v.lights = {ambient(0.3f), directional({0, 0, -1})};
  scene::DrawItem edges = item(cube, glm::translate(glm::mat4(1.0f), {-1.3f, 0, 0}) * tilt(), {1, 1, 1});
  edges.lod = scene::Lod::Edges;
  scene::DrawItem bound = item(sphere, glm::mat4(1.0f), {1, 0.5f, 0});
  bound.lod = scene::Lod::Bound;
  scene::DrawItem off = item(cube, glm::translate(glm::mat4(1.0f), {1.3f, 0, 0}), {1, 0, 0});
  off.lod = scene::Lod::Off;
  v.items = {edges, bound, off};
  Image img = render(window_with({v}));
  // OFF draws nothing where its cube would be.
  glm::ivec2 a = project(v, {0.8f, 0.5f, 0}, 0, 0, W, H), b = project(v, {1.8f, -0.5f, 0}, 0, 0, W, H);
  EXPECT_EQ(count_foreground(img, a.x, a.y, b.x, b.y), 0);
  // BOUND: the sphere's box outline, not the sphere: its centre stays background, a
  // point on the box's left edge is drawn in the surface colour.
  EXPECT_TRUE(is_background(pixel(img, W / 2, H / 2)));
  glm::ivec2 e = project(v, {-0.5f, 0.0f, 0.5f}, 0, 0, W, H);
  bool found = false;  // a 1 px antialiased line: orange-ish within a pixel
  for (int dx = -1; dx <= 1; ++dx) {
    Px q = pixel(img, e.x + dx, e.y);
    found = found || (q[0] > 150 && q[0] > q[1] && q[1] > q[2]);
  }
  EXPECT_TRUE(found) << "no box edge at " << e.x << "," << e.y;
  // EDGES: white lines, unfilled.
  glm::ivec2 c = project(v, {-1.3f, 0, 0}, 0, 0, W, H);
  EXPECT_GT(count_foreground(img, c.x - 30, c.y - 30, c.x + 30, c.y + 30), 50);
  EXPECT_LT(count_foreground(img, c.x - 30, c.y - 30, c.x + 30, c.y + 30), 60 * 60 / 3);
  expect_golden(img, "lod_edges_bound_off");
}

TEST_F(RendererGolden, ThickOnTopLinesAndPoints) {
  scene::MeshBuffers cube = make_cube(7);
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.4f, true);
  v.lights = {ambient(0.3f), directional({-0.3f, -0.5f, -1})};
  v.items = {item(cube, glm::mat4(1.0f), {0.6f, 0.6f, 0.6f})};
  v.items[0].material.ks = 0.0f;
  scene::Overlay red;  // behind the cube, but on top
  red.kind = scene::OverlayKind::Boundary;
  red.lines.points = {{-1.2f, 0, -1}, {1.2f, 0, -1}};
  red.lines.color = {1, 0, 0, 1};
  red.lines.width_px = 8.0f;
  red.lines.on_top = true;
  scene::Overlay green;  // behind the cube and depth-tested: hidden where it passes behind
  green.kind = scene::OverlayKind::ControlMesh;
  green.lines.points = {{0.25f, -1.2f, -1}, {0.25f, 1.2f, -1}};
  green.lines.color = {0, 1, 0, 1};
  green.lines.width_px = 4.0f;
  scene::Overlay pts;
  pts.kind = scene::OverlayKind::Sites;
  pts.points.points = {{-0.8f, 0.6f, 0.6f}, {0.8f, 0.6f, 0.6f}};
  pts.points.color = {1, 1, 0, 1};
  pts.points.size_px = 10.0f;
  v.overlays = {red, green, pts};
  Image img = render(window_with({v}));
  // The red line crosses the cube's centre: on top. Its width is 8 px.
  EXPECT_TRUE(near(pixel(img, W / 2, H / 2), {1, 0, 0}, 10)) << str(pixel(img, W / 2, H / 2));
  int run = 0;
  for (int y = 0; y < H; ++y) run += near(pixel(img, W / 2, y), {1, 0, 0}, 60);
  EXPECT_GE(run, 7);
  EXPECT_LE(run, 10);
  // The green line is hidden by the cube but visible outside it.
  glm::ivec2 g_in = project(v, {0.25f, 0.3f, -1}, 0, 0, W, H);
  glm::ivec2 g_out = project(v, {0.25f, 1.0f, -1}, 0, 0, W, H);
  EXPECT_FALSE(near(pixel(img, g_in.x, g_in.y), {0, 1, 0}, 60)) << str(pixel(img, g_in.x, g_in.y));
  EXPECT_TRUE(near(pixel(img, g_out.x, g_out.y), {0, 1, 0}, 20)) << str(pixel(img, g_out.x, g_out.y));
  // Points are discs of 10 px.
  glm::ivec2 p = project(v, {-0.8f, 0.6f, 0.6f}, 0, 0, W, H);
  EXPECT_TRUE(near(pixel(img, p.x, p.y), {1, 1, 0}, 10)) << str(pixel(img, p.x, p.y));
  EXPECT_FALSE(near(pixel(img, p.x + 6, p.y + 6), {1, 1, 0}, 60));  // square corner cut
  expect_golden(img, "lines_points");

  // Toggles switch overlay kinds off: no red, no yellow.
  render::RenderToggles off;
  off.boundary = false;
  off.sites = false;
  Image img2 = render(window_with({v}), {}, off);
  EXPECT_FALSE(near(pixel(img2, W / 2, H / 2), {1, 0, 0}, 60));
  EXPECT_FALSE(near(pixel(img2, p.x, p.y), {1, 1, 0}, 60));
}

// A curve item (DrawItem::lines): unlit lines in its material colour, as wide as the
// line set says, depth-tested against surfaces; lod OFF draws nothing.
TEST_F(RendererGolden, CurveItemsAreUnlitLinesInTheirMaterialColour) {
  scene::MeshBuffers cube = make_cube(9);
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.4f, true);
  v.lights = {ambient(0.1f)};  // dim: a lit line would come out dark
  v.items = {item(cube, glm::mat4(1.0f), {0.6f, 0.6f, 0.6f})};
  scene::LineSet curve;
  curve.points = {{0.0f, -1.2f, 0.8f}, {0.0f, 1.2f, 0.8f}, {0.6f, -1.2f, -1.0f}, {0.6f, 1.2f, -1.0f}};
  curve.width_px = 2.0f;
  curve.color = {0, 0, 0, 1};  // not used: the material's colour is
  DrawItem line;
  line.lines = &curve;
  line.material.color = {0.8f, 0.2f, 0.4f};
  line.unlit = true;
  v.items.push_back(line);
  Image img = render(window_with({v}));
  const glm::vec3 c(0.8f, 0.2f, 0.4f);
  // In front of the cube: the exact colour, about 2 px wide.
  glm::ivec2 a = project(v, {0.0f, 0.3f, 0.8f}, 0, 0, W, H);
  int run = 0;
  for (int x = a.x - 6; x <= a.x + 6; ++x) run += near(pixel(img, x, a.y), c, 40);
  EXPECT_GE(run, 2);
  EXPECT_LE(run, 4);
  bool exact = false;
  for (int x = a.x - 2; x <= a.x + 2; ++x) exact |= near(pixel(img, x, a.y), c, 4);
  EXPECT_TRUE(exact) << str(pixel(img, a.x, a.y));
  // Behind the cube: hidden; beside it: drawn.
  glm::ivec2 hidden = project(v, {0.6f, 0.0f, -1.0f}, 0, 0, W, H);
  glm::ivec2 seen = project(v, {0.6f, 1.1f, -1.0f}, 0, 0, W, H);
  EXPECT_FALSE(near(pixel(img, hidden.x, hidden.y), c, 60)) << str(pixel(img, hidden.x, hidden.y));
  bool beside = false;
  for (int x = seen.x - 2; x <= seen.x + 2; ++x) beside |= near(pixel(img, x, seen.y), c, 20);
  EXPECT_TRUE(beside);
  EXPECT_EQ(renderer_->stats().items, 2u);
  v.items[1].lod = scene::Lod::Off;
  Image off = render(window_with({v}));
  for (int x = a.x - 6; x <= a.x + 6; ++x) EXPECT_FALSE(near(pixel(off, x, a.y), c, 40));
}

TEST_F(RendererGolden, TwoViewportsParallelAndPerspective) {
  scene::MeshBuffers cube = make_cube(8);
  // Upper-left quarter: parallel; lower-right quarter: perspective.
  View a = look_at_view({2, 1.5f, 3}, {0, 0, 0}, 1.0f, false);
  a.x = 0.0f; a.y = 0.0f; a.w = 0.5f; a.h = 0.5f;
  a.lights = {ambient(0.2f), directional({-0.5f, -1, -0.7f})};
  View b = look_at_view({2, 1.5f, 3}, {0, 0, 0}, 0.25f, true);
  b.x = 0.5f; b.y = 0.5f; b.w = 0.5f; b.h = 0.5f;
  b.lights = a.lights;
  a.items = b.items = {item(cube, glm::mat4(1.0f), {0.9f, 0.8f, 0.3f})};
  Image img = render(window_with({a, b}));
  EXPECT_EQ(count_foreground(img, W / 2, 0, W, H / 2), 0);  // upper right empty
  EXPECT_EQ(count_foreground(img, 0, H / 2, W / 2, H), 0);  // lower left empty
  EXPECT_GT(count_foreground(img, 0, 0, W / 2, H / 2), 300);
  EXPECT_GT(count_foreground(img, W / 2, H / 2, W, H), 300);
  expect_golden(img, "two_viewports");
}

TEST_F(RendererGolden, EachLightTypeFollowsTheModel) {
  // Four quarters, one light type each, over a large facing quad (PHONG, ks = 0, so
  // the expected values follow from spec 11.5 by hand).
  scene::MeshBuffers quad = make_quad(9, 6.0f);
  const glm::vec3 c(0.8f, 0.6f, 0.4f);
  std::vector<View> views;
  const scene::Light lights[4] = {ambient(0.5f), directional({0, -0.6f, -0.8f}),
                                  point_light({0, 0, 1.5f}, 1.0f, 2.0f),
                                  spot_light({0, 0, 2.0f}, {0, 0, -1}, 20.0f, 4.0f)};
  for (int i = 0; i < 4; ++i) {
    View v = look_at_view({0, 0, 5}, {0, 0, 0}, 1.5f, false);
    v.x = 0.5f * (i % 2);
    v.y = 0.5f * (i / 2);
    v.w = v.h = 0.5f;
    v.lights = {lights[i]};
    scene::DrawItem it = item(quad, glm::mat4(1.0f), c, scene::Shading::Phong);
    it.material.ks = 0.0f;
    v.items = {it};
    views.push_back(v);
  }
  Image img = render(window_with(views));
  const int qw = W / 2, qh = H / 2;
  auto at = [&](int i, const glm::vec3& p) {
    glm::ivec2 q = project(views[static_cast<size_t>(i)], p, (i % 2) * qw, (i / 2) * qh, qw, qh);
    return pixel(img, q.x, q.y);
  };
  // Ambient: ka * 0.5 * c everywhere.
  EXPECT_TRUE(near(at(0, {0, 0, 0}), 0.5f * c, 2)) << str(at(0, {0, 0, 0}));
  EXPECT_TRUE(near(at(0, {1, 1, 0}), 0.5f * c, 2));
  // Directional: kd * (n . -dir) * c = 0.8 c, uniform.
  EXPECT_TRUE(near(at(1, {0, 0, 0}), 0.8f * c, 2)) << str(at(1, {0, 0, 0}));
  EXPECT_TRUE(near(at(1, {1, -1, 0}), 0.8f * c, 2));
  // Point at distance 1.5, falloff 2: (1/1.5)^2 = 0.444; at (1,0,0): d^2 = 3.25,
  // attenuation 1/3.25 and n.l = 1.5/sqrt(3.25).
  EXPECT_TRUE(near(at(2, {0, 0, 0}), (1.0f / 2.25f) * c, 2)) << str(at(2, {0, 0, 0}));
  float d = std::sqrt(3.25f);
  EXPECT_TRUE(near(at(2, {1, 0, 0}), (1.0f / 3.25f) * (1.5f / d) * c, 2)) << str(at(2, {1, 0, 0}));
  // Spot: full on its axis; cos^4 of the off-axis angle inside; black outside 20 deg
  // (the cone meets the plane at radius 2 tan 20 = 0.73).
  EXPECT_TRUE(near(at(3, {0, 0, 0}), c, 2)) << str(at(3, {0, 0, 0}));
  float cosa = 2.0f / std::sqrt(4.0f + 0.25f);
  EXPECT_TRUE(near(at(3, {0.5f, 0, 0}), std::pow(cosa, 4.0f) * cosa * c, 2)) << str(at(3, {0.5f, 0, 0}));
  EXPECT_TRUE(near(at(3, {1.0f, 0, 0}), glm::vec3(0.0f), 0)) << str(at(3, {1.0f, 0, 0}));
  expect_golden(img, "light_types");
}

// Fixed-function lighting's infinite viewer (lighting.glsl): with a directional light the
// highlight depends on the normal alone, so a flat face is one colour under a parallel
// and under a perspective camera alike. (A local viewer, the direction to the eye
// point, made one flat gear face of GearMovie.slf range from (94,94,187) to
// (196,196,255).) The expected value is the formula: kd n.l + ks (n.h)^e with h between
// the light and the camera axis.
TEST_F(RendererGolden, FlatFaceIsOneColourUnderEitherCamera) {
  scene::MeshBuffers quad = make_quad(11, 6.0f);
  const glm::vec3 c(0.3f, 0.3f, 0.7f);
  const glm::vec3 light_dir = glm::normalize(glm::vec3(0.3f, -0.5f, -0.8f));
  for (const bool perspective : {false, true}) {
    View v = look_at_view({0, 0, 5}, {0, 0, 0}, perspective ? 0.04f : 1.2f, perspective);  // the quad fills the view
    v.lights = {directional(light_dir)};
    scene::DrawItem it = item(quad, glm::mat4(1.0f), c, scene::Shading::Phong);
    it.material.ka = 0.0f;
    it.material.kd = 0.6f;
    it.material.ks = 0.5f;
    it.material.exponent = 8.0f;
    v.items = {it};
    Image img = render(window_with({v}));
    const glm::vec3 l = -light_dir, h = glm::normalize(l + glm::vec3(0, 0, 1));
    const glm::vec3 want = 0.6f * l.z * c + 0.5f * std::pow(h.z, 8.0f) * glm::vec3(1.0f);
    int lo = 255, hi = 0;
    for (int y = 10; y < H - 10; y += 7)
      for (int x = 10; x < W - 10; x += 7) {
        const Px p = pixel(img, x, y);
        ASSERT_FALSE(is_background(p)) << x << "," << y;
        lo = std::min(lo, p[2]);
        hi = std::max(hi, p[2]);
      }
    EXPECT_LE(hi - lo, 1) << (perspective ? "perspective" : "parallel");
    EXPECT_TRUE(near(pixel(img, W / 2, H / 2), want, 2)) << str(pixel(img, W / 2, H / 2));
  }
}

// FLAT lights a whole facet with one normal (MeshBuffers::facet_triangles, read by
// gl_PrimitiveID): a non-planar quad is one colour, as SLIDE drew it. Without the facet
// list each triangle takes its own plane and the two halves differ.
TEST_F(RendererGolden, FlatShadesAWholeNonPlanarFacetInOneColour) {
  scene::MeshBuffers quad = make_quad(12, 2.4f);
  quad.positions[2].z = 0.9f;  // lift one corner: the quad's two triangles tilt apart
  quad.facet_triangles = {2};
  quad.geometry_version += 1;
  View v = look_at_view({0, 0, 5}, {0, 0, 0}, 1.5f, false);
  v.lights = {directional(glm::normalize(glm::vec3(0.6f, -0.2f, -0.8f)))};
  v.items = {item(quad, glm::mat4(1.0f), glm::vec3(0.8f, 0.6f, 0.4f))};
  v.items[0].material.ka = 0.0f;
  const View seen = v;
  auto halves = [&](const Image& img) {
    // Points inside the (0 1 2) and (0 2 3) triangles.
    const glm::ivec2 a = project(seen, {0.6f, -0.6f, 0.1f}, 0, 0, W, H), b = project(seen, {-0.6f, 0.6f, 0.1f}, 0, 0, W, H);
    return std::pair{pixel(img, a.x, a.y), pixel(img, b.x, b.y)};
  };
  const auto [p, q] = halves(render(window_with({v})));
  ASSERT_FALSE(is_background(p));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], q[i], 1) << str(p) << " vs " << str(q);
  scene::MeshBuffers plain = quad;  // the same quad without its facet list
  plain.id = 13;
  plain.facet_triangles.clear();
  v.items[0].mesh = &plain;
  const auto [r, t] = halves(render(window_with({v})));
  EXPECT_GT(std::abs(r[0] - t[0]) + std::abs(r[1] - t[1]), 10) << str(r) << " vs " << str(t);
}

// A lit sphere under a parallel (left) and a perspective (right) camera. With the
// infinite viewer the highlight sits where the normal is the half vector between the
// light and the camera axis, in both views: the brightest pixel of each half is the
// projection of radius x h (to a few pixels: facets and the exponent's flat top).
TEST_F(RendererGolden, LitSphereUnderParallelAndPerspectiveCameras) {
  scene::MeshBuffers sphere = make_sphere(14, 1.0f, 24, 36);
  const glm::vec3 light_dir = glm::normalize(glm::vec3(-0.4f, -0.5f, -0.75f));
  std::vector<View> views;
  for (const bool perspective : {false, true}) {
    View v = look_at_view({0, 0, 6}, {0, 0, 0}, perspective ? 0.25f : 1.4f, perspective);
    v.x = perspective ? 0.5f : 0.0f;
    v.w = 0.5f;
    v.lights = {ambient(0.15f), directional(light_dir)};
    scene::DrawItem it = item(sphere, glm::mat4(1.0f), glm::vec3(0.2f, 0.45f, 0.8f), scene::Shading::Phong);
    it.material.ka = 1.0f;
    it.material.kd = 0.8f;
    it.material.ks = 0.6f;
    it.material.exponent = 40.0f;
    v.items = {it};
    views.push_back(v);
  }
  Image img = render(window_with(views));
  const glm::vec3 h = glm::normalize(-light_dir + glm::vec3(0, 0, 1));
  for (int half = 0; half < 2; ++half) {
    int bx = 0, by = 0, best = -1;
    for (int y = 0; y < H; ++y)
      for (int x = half * W / 2; x < (half + 1) * W / 2; ++x) {
        const Px p = pixel(img, x, y);
        if (p[0] + p[1] + p[2] > best) best = p[0] + p[1] + p[2], bx = x, by = y;
      }
    const glm::ivec2 want = project(views[half], h, half * W / 2, 0, W / 2, H);
    EXPECT_LE(std::abs(bx - want.x) + std::abs(by - want.y), 4)
        << (half ? "perspective" : "parallel") << ": brightest at " << bx << "," << by << ", h projects to "
        << want.x << "," << want.y;
    EXPECT_GT(best, 600) << "no highlight";
  }
  expect_golden(img, "sphere_cameras");
}

TEST_F(RendererGolden, BatchesUseFrameMaterials) {
  scene::MeshBuffers cube = make_cube(10);
  cube.batches = {{0, 6, 0}, {6, 6, 1}};  // faces +x,-x,+y: material 0; the rest: 1
  Frame frame;
  frame.materials.resize(2);
  frame.materials[0].color = {1, 0, 0};
  frame.materials[1].color = {0, 0, 1};
  for (auto& m : frame.materials) m.ks = 0.0f;
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.3f, true);
  v.lights = {ambient(1.0f)};
  v.items = {item(cube, glm::mat4(1.0f), {0, 1, 0})};
  Image img = render(window_with({v}), frame);
  EXPECT_TRUE(near(pixel(img, W / 2, H / 2), {0, 0, 1}, 2)) << str(pixel(img, W / 2, H / 2));  // +z face
}

TEST_F(RendererGolden, BadInputDrawsWithoutErrors) {
  scene::MeshBuffers broken = make_cube(11);
  broken.triangles.push_back(999);  // dangling index, and an incomplete triangle
  broken.triangles.insert(broken.triangles.end(), {1000, 1, 2});
  broken.edges.push_back(5000);
  broken.normals.pop_back();  // wrong size: treated as no normals (flat)
  scene::MeshBuffers empty;
  empty.id = 12;
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.3f, true);
  for (int i = 0; i < 10; ++i) v.lights.push_back(ambient(0.05f));
  v.items = {item(broken, glm::mat4(1.0f), {1, 1, 1}, scene::Shading::Phong),
             item(empty, glm::mat4(1.0f), {1, 1, 1}), DrawItem{}};
  View degenerate = v;
  degenerate.w = 0.0f;  // zero-size viewport
  View nan = v;
  nan.x = std::nanf("");
  Image img = render(window_with({v, degenerate, nan}));  // render() checks glGetError
  EXPECT_EQ(renderer_->stats().lights_ignored, 2u);
  EXPECT_EQ(renderer_->stats().views, 1u);
  EXPECT_FALSE(is_background(pixel(img, W / 2, H / 2)));
  renderer_->draw(window_with({v}), {}, 0, 0, {});  // no framebuffer: nothing, no crash
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(RendererGolden, CacheUploadsOnlyWhatChanged) {
  render::Renderer r;
  std::string err;
  ASSERT_TRUE(r.init(&err)) << err;
  scene::MeshBuffers cube = make_cube(20);
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.3f, true);
  v.items = {item(cube, glm::mat4(1.0f), {1, 1, 1})};
  WindowFrame wf = window_with({v});
  r.draw(wf, {}, W, H, {});
  r.draw(wf, {}, W, H, {});
  EXPECT_EQ(r.cache().stats().vertex_uploads, 1u);
  EXPECT_EQ(r.cache().stats().index_uploads, 1u);
  cube.positions[0].x += 0.01f;
  ++cube.geometry_version;  // a slider moved a vertex
  r.draw(wf, {}, W, H, {});
  EXPECT_EQ(r.cache().stats().vertex_uploads, 2u);
  EXPECT_EQ(r.cache().stats().index_uploads, 1u);
  ++cube.topology_version;
  r.draw(wf, {}, W, H, {});
  EXPECT_EQ(r.cache().stats().index_uploads, 2u);
  EXPECT_EQ(r.cache().size(), 1u);
  r.set_max_idle_frames(3);
  WindowFrame nothing = window_with({});
  for (int i = 0; i < 5; ++i) r.draw(nothing, {}, W, H, {});
  EXPECT_EQ(r.cache().size(), 0u);
  EXPECT_EQ(r.cache().stats().evictions, 1u);
  r.release();
}

TEST_F(RendererGolden, MirroredModelKeepsFrontFaces) {
  // Camera on the axis, light along it: the cube looks the same mirrored in x. If the
  // mirror's reversed winding were not compensated, SOLID culling would remove the
  // near faces and show the smaller far ones.
  scene::MeshBuffers cube = make_cube(30);
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.3f, true);
  v.lights = {ambient(0.2f), directional({0, 0, -1})};
  scene::DrawItem it = item(cube, glm::mat4(1.0f), {0.3f, 0.7f, 0.9f});
  it.material.ks = 0.0f;
  v.items = {it};
  Image plain = render(window_with({v}));
  v.items[0].model = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
  Image mirrored = render(window_with({v}));
  CompareResult c = compare_images(mirrored, plain, Tolerance{2, 0.999});
  EXPECT_TRUE(c.ok) << c.summary;
  EXPECT_TRUE(near(pixel(mirrored, W / 2, H / 2), glm::min(glm::vec3(0.3f, 0.7f, 0.9f) * 1.2f, glm::vec3(1.0f)), 2))
      << str(pixel(mirrored, W / 2, H / 2));
}

TEST_F(RendererGolden, ThickLineThroughTheEyePlaneIsClipped) {
  // A segment from in front of the camera to far behind it: clipped at the near plane
  // it is a finite quad, not a screen-filling one, and its visible part is drawn.
  View v = look_at_view({0, 0, 3}, {0, 0, 0}, 0.4f, true);
  scene::Overlay o;
  o.lines.points = {{-0.3f, 0.1f, 0.0f}, {0.3f, 0.1f, 10.0f}};
  o.lines.color = {1, 0, 0, 1};
  o.lines.width_px = 6.0f;
  v.overlays = {o};
  Image img = render(window_with({v}));
  int fg = count_foreground(img, 0, 0, W, H);
  EXPECT_GT(fg, 50);
  EXPECT_LT(fg, W * H / 4);
  glm::ivec2 p = project(v, {-0.3f, 0.1f, 0.0f}, 0, 0, W, H);
  EXPECT_TRUE(near(pixel(img, p.x + 2, p.y), {1, 0, 0}, 40)) << str(pixel(img, p.x + 2, p.y));
}

TEST_F(RendererGolden, UnlitUsesVertexColoursWithoutLights) {
  scene::MeshBuffers quad = make_quad(31, 2.0f);
  quad.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  View v = look_at_view({0, 0, 5}, {0, 0, 0}, 1.0f, false);  // no lights at all
  scene::DrawItem it = item(quad, glm::mat4(1.0f), {0.5f, 0.5f, 0.5f});
  it.unlit = true;
  v.items = {it};
  Image img = render(window_with({v}));
  // Near each corner its own colour; the centre lies on the shared diagonal 0-2, so
  // it is the midpoint of red and blue.
  EXPECT_TRUE(near(pixel(img, W / 2, H / 2), {0.5f, 0.0f, 0.5f}, 3)) << str(pixel(img, W / 2, H / 2));
  glm::ivec2 c0 = project(v, {-0.95f, -0.95f, 0}, 0, 0, W, H);
  glm::ivec2 c2 = project(v, {0.95f, 0.95f, 0}, 0, 0, W, H);
  EXPECT_TRUE(near(pixel(img, c0.x, c0.y), {1, 0, 0}, 20)) << str(pixel(img, c0.x, c0.y));
  EXPECT_TRUE(near(pixel(img, c2.x, c2.y), {0, 0, 1}, 20)) << str(pixel(img, c2.x, c2.y));
  // Without colours an unlit item is its material colour, flat.
  quad.colors.clear();
  ++quad.geometry_version;
  Image plain = render(window_with({v}));
  EXPECT_TRUE(near(pixel(plain, W / 2, H / 2), {0.5f, 0.5f, 0.5f}, 1));
  EXPECT_TRUE(near(pixel(plain, c0.x, c0.y), {0.5f, 0.5f, 0.5f}, 1));
}

TEST_F(RendererGolden, WireframeAndNormalsToggles) {
  scene::MeshBuffers cube = make_cube(32);
  WindowFrame wf = flat_cube_window(cube);
  auto count = [](const Image& img, const glm::vec3& c, int tol) {
    int n = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) n += near(pixel(img, x, y), c, tol);
    return n;
  };
  render::RenderToggles t;
  Image plain = render(wf, {}, t);
  t.wireframe = true;
  t.wireframe_color = {0, 0, 0, 1};
  Image wire = render(wf, {}, t);
  t.wireframe = false;
  t.normals = true;
  t.normals_color = {0, 1, 0, 1};
  Image normals = render(wf, {}, t);
  EXPECT_LT(count(plain, {0, 0, 0}, 12), 10);
  EXPECT_GT(count(wire, {0, 0, 0}, 12), 150);  // the 9 visible edges, in black
  EXPECT_EQ(count(plain, {0, 1, 0}, 40), 0);
  EXPECT_GT(count(normals, {0, 1, 0}, 40), 10);  // short green normals at the corners
}

TEST(HeadlessContext, BadSizesAndNamesAreErrors) {
  std::string err;
  EXPECT_EQ(context::create_headless_context(context::HeadlessBackend::OSMesa, 0, 10, &err), nullptr);
  EXPECT_NE(err.find("out of range"), std::string::npos) << err;
  EXPECT_EQ(context::create_headless_context(context::HeadlessBackend::Egl, 10, 100000, &err), nullptr);
  EXPECT_EQ(context::parse_backend("osmesa"), context::HeadlessBackend::OSMesa);
  EXPECT_EQ(context::parse_backend("egl"), context::HeadlessBackend::Egl);
  EXPECT_FALSE(context::parse_backend("glx").has_value());
  EXPECT_TRUE(context::read_rgba(0, 5).empty());
}

// The same picture from the EGL surfaceless backend, in the same process.
TEST(RendererEgl, MatchesOSMesaGolden) {
  std::string err;
  auto egl = context::create_headless_context(context::HeadlessBackend::Egl, W, H, &err);
  if (!egl) GTEST_SKIP() << "EGL surfaceless not available here: " << err;
  render::Renderer r;
  ASSERT_TRUE(r.init(&err)) << err;
  scene::MeshBuffers cube = make_cube(1);
  r.draw(flat_cube_window(cube), {}, W, H, {});
  glFinish();
  Image img{W, H, context::read_rgba(W, H)};
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(r.stats().msaa_samples, 4);
  EXPECT_TRUE(is_background(pixel(img, 0, 0))) << str(pixel(img, 0, 0));
  Image golden;
  ASSERT_TRUE(render::read_png(std::string(SLV_GOLDEN_DIR) + "/flat_cube.png", &golden, &err)) << err;
  CompareResult c = compare_images(img, golden);
  EXPECT_TRUE(c.ok) << c.summary;
  r.release();
}

// One binary renders headless and in a GLFW window (design.md 6: link order).
TEST(RendererWindow, WindowMatchesHeadless) {
  std::string why;
  if (!context::glfw_available(&why)) GTEST_SKIP() << why;
  context::WindowOptions opt;
  opt.width = W;
  opt.height = H;
  opt.visible = false;
  opt.title = "slideview render test";
  auto win = context::GlfwWindow::create(opt, &why);
  ASSERT_NE(win, nullptr) << why;
  int fw = 0, fh = 0;
  win->framebuffer_size(&fw, &fh);
  ASSERT_EQ(fw, W);
  ASSERT_EQ(fh, H);
  render::Renderer r;
  ASSERT_TRUE(r.init(&why)) << why;
  scene::MeshBuffers cube = make_cube(1);
  r.draw(flat_cube_window(cube), {}, W, H, {});
  glFinish();
  Image img{W, H, context::read_rgba(W, H)};
  EXPECT_TRUE(is_background(pixel(img, 0, 0))) << str(pixel(img, 0, 0));
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  GoldenCheck c = check_golden(img, std::string(SLV_GOLDEN_DIR) + "/flat_cube.png",
                               std::string(SLV_GOLDEN_OUT) + "/window");
  EXPECT_TRUE(c.ok || c.updated) << c.message << " (window samples " << samples
                                 << ", renderer msaa " << r.stats().msaa_samples << ")";
  r.release();
  win.reset();
  // Headless still works after the window (glad reloaded through OSMesa).
  auto ctx = context::create_headless_context(context::HeadlessBackend::OSMesa, W, H, &why);
  ASSERT_NE(ctx, nullptr) << why;
  render::Renderer r2;
  ASSERT_TRUE(r2.init(&why)) << why;
  r2.draw(flat_cube_window(cube), {}, W, H, {});
  glFinish();
  Image again{W, H, context::read_rgba(W, H)};
  Image golden;
  ASSERT_TRUE(render::read_png(std::string(SLV_GOLDEN_DIR) + "/flat_cube.png", &golden, &why)) << why;
  EXPECT_TRUE(compare_images(again, golden).ok);
  r2.release();
}

}  // namespace
}  // namespace slv::golden
