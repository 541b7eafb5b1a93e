// app/main/window_layout: exact rectangles for the screens slideview must serve
// (1366x768 up), panels too tall for the screen, several panels, a portrait screen.
#include <gtest/gtest.h>

#include "main/window_layout.h"

namespace slv::app {
namespace {

bool overlap(const Rect& a, const Rect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}
bool inside(const Rect& a, const Rect& screen) {
  return a.x >= screen.x && a.y >= screen.y && a.right() <= screen.right() && a.bottom() <= screen.bottom();
}
// No two frames overlap and every frame is on the screen.
void expect_sound(const LayoutInput& in, const Layout& l) {
  std::vector<Rect> all;
  for (const Rect& g : l.gl) all.push_back(outer(g, in.frame));
  for (const PanelPlace& p : l.panels) all.push_back(outer(p.client, in.frame));
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_TRUE(inside(all[i], in.screen)) << "window " << i;
    for (size_t j = i + 1; j < all.size(); ++j) EXPECT_FALSE(overlap(all[i], all[j])) << i << " vs " << j;
  }
}

// The demo scene on the smallest screen, openbox-like frames: the panel goes right of
// the GL window, nothing shrinks, the block is centred.
TEST(WindowLayout, Demo1366x768) {
  LayoutInput in;
  in.screen = {0, 0, 1366, 768};
  in.frame = {1, 20, 1, 1};
  in.gl = {{683, 384}};
  in.panels = {{303, 370}};
  const Layout l = layout_windows(in);
  EXPECT_FALSE(l.panels_below);
  EXPECT_EQ(l.gl[0], (Rect{185, 201, 683, 384}));
  EXPECT_EQ(l.panels[0].client, (Rect{878, 201, 303, 370}));
  EXPECT_FALSE(l.panels[0].scrolls);
  expect_sound(in, l);
}

TEST(WindowLayout, Terrain1920x1080) {
  LayoutInput in;
  in.screen = {0, 0, 1920, 1080};
  in.frame = {1, 20, 1, 1};
  in.gl = {{800, 600}};
  in.panels = {{464, 474}};
  const Layout l = layout_windows(in);
  EXPECT_EQ(l.gl[0], (Rect{323, 249, 800, 600}));
  EXPECT_EQ(l.panels[0].client, (Rect{1133, 249, 464, 474}));
  expect_sound(in, l);
}

// A panel taller than the screen is cut to it (minus its frame), gains a scroll bar's
// width, and starts at the top.
TEST(WindowLayout, TallPanelScrolls) {
  LayoutInput in;
  in.screen = {0, 0, 1366, 768};
  in.frame = {1, 20, 1, 1};
  in.gl = {{800, 600}};
  in.panels = {{400, 1200}};
  const Layout l = layout_windows(in);
  ASSERT_TRUE(l.panels[0].scrolls);
  EXPECT_EQ(l.panels[0].client, (Rect{880, 20, 416, 747}));
  EXPECT_EQ(l.gl[0], (Rect{70, 20, 800, 600}));
  expect_sound(in, l);
}

// A GL window too big for what the panel leaves shrinks, keeping its 4:3 aspect.
TEST(WindowLayout, GlShrinksKeepingAspect) {
  LayoutInput in;
  in.screen = {0, 0, 1366, 768};
  in.frame = {1, 20, 1, 1};
  in.gl = {{1200, 900}};
  in.panels = {{500, 300}};
  const Layout l = layout_windows(in);
  EXPECT_FALSE(l.panels_below);
  EXPECT_EQ(l.gl[0], (Rect{1, 73, 854, 640}));
  EXPECT_EQ(l.panels[0].client, (Rect{865, 73, 500, 300}));
  expect_sound(in, l);
  in.keep_gl_size = true;  // --size: as asked, even if it does not fit
  EXPECT_EQ(layout_windows(in).gl[0].w, 1200);
  EXPECT_EQ(layout_windows(in).gl[0].h, 900);
}

// Panels fill a column top to bottom, then the next column.
TEST(WindowLayout, PanelsInColumns) {
  LayoutInput in;
  in.screen = {0, 0, 1366, 768};
  in.gl = {{600, 400}};
  in.panels = {{300, 300}, {300, 300}, {300, 300}};
  const Layout l = layout_windows(in);
  EXPECT_EQ(l.gl[0], (Rect{75, 80, 600, 400}));
  EXPECT_EQ(l.panels[0].client, (Rect{683, 80, 300, 300}));
  EXPECT_EQ(l.panels[1].client, (Rect{683, 388, 300, 300}));
  EXPECT_EQ(l.panels[2].client, (Rect{991, 80, 300, 300}));
  expect_sound(in, l);
}

// On a narrow (portrait) screen the panels go below: the GL window stays whole there.
TEST(WindowLayout, NarrowScreenPanelsBelow) {
  LayoutInput in;
  in.screen = {0, 0, 800, 1280};
  in.gl = {{800, 600}};
  in.panels = {{500, 300}};
  const Layout l = layout_windows(in);
  EXPECT_TRUE(l.panels_below);
  EXPECT_EQ(l.gl[0], (Rect{0, 186, 800, 600}));
  EXPECT_EQ(l.panels[0].client, (Rect{0, 794, 500, 300}));
  expect_sound(in, l);
}

// A work area that does not start at 0,0 (a desktop panel at the top-left) offsets all.
TEST(WindowLayout, WorkAreaOffset) {
  LayoutInput in;
  in.screen = {40, 30, 1366, 768};
  in.frame = {1, 20, 1, 1};
  in.gl = {{683, 384}};
  in.panels = {{303, 370}};
  const Layout l = layout_windows(in);
  EXPECT_EQ(l.gl[0], (Rect{225, 231, 683, 384}));
  EXPECT_EQ(l.panels[0].client, (Rect{918, 231, 303, 370}));
}

// Two GL windows share the row and shrink alike.
TEST(WindowLayout, TwoGlWindows) {
  LayoutInput in;
  in.screen = {0, 0, 1366, 768};
  in.gl = {{800, 600}, {400, 600}};
  in.panels = {{300, 400}};
  const Layout l = layout_windows(in);
  // Room for the GL row: 1366 - 300 - 8 (panel) - 8 (between the two) = 1050 of 1200.
  EXPECT_FALSE(l.panels_below);
  EXPECT_EQ(l.gl[0], (Rect{0, 121, 700, 525}));
  EXPECT_EQ(l.gl[1], (Rect{708, 121, 350, 525}));
  EXPECT_EQ(l.panels[0].client, (Rect{1066, 121, 300, 400}));
  expect_sound(in, l);
}


// More panels than the screen holds beside a GL window: the GL window keeps 30% of its
// size, the panels stay on screen (over it and one another: crowded).
TEST(WindowLayout, CrowdedKeepsAUsableGlWindow) {
  LayoutInput in;
  in.screen = {0, 0, 1366, 768};
  in.gl = {{1000, 1000}};
  in.panels = std::vector<Size>(8, Size{400, 700});
  const Layout l = layout_windows(in);
  EXPECT_TRUE(l.crowded);
  EXPECT_EQ(l.gl[0].w, 300);
  EXPECT_EQ(l.gl[0].h, 300);
  for (const PanelPlace& p : l.panels) EXPECT_TRUE(inside(p.client, in.screen));
  EXPECT_EQ(l.panels[0].client.x, 0) << "a block wider than the screen starts at its left edge";
  EXPECT_EQ(l.panels[7].client.x, 966) << "columns past the right edge pile up against it";
}

// --size wider than the room left: the GL window keeps it, the panel stays on screen.
TEST(WindowLayout, KeptSizePanelStaysOnScreen) {
  LayoutInput in;
  in.screen = {0, 0, 1366, 768};
  in.gl = {{1200, 700}};
  in.panels = {{300, 300}};
  in.keep_gl_size = true;
  const Layout l = layout_windows(in);
  EXPECT_EQ(l.gl[0], (Rect{0, 34, 1200, 700}));
  EXPECT_EQ(l.panels[0].client, (Rect{1066, 34, 300, 300}));
}

}  // namespace
}  // namespace slv::app
