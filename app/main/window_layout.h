// Where the viewer puts its windows: the GL window(s) and the scene's Tk panels side by
// side, never over one another, all inside the screen. Pure arithmetic (no GLFW, no
// Tk), so the rules are unit-tested with exact rectangles; window_placement.cpp feeds
// it the real sizes and applies the result.
//
// The rules:
//   - Panels go in columns at the right of the GL windows (a new column when the next
//     panel would run off the bottom), or in rows below them; whichever leaves the GL
//     windows larger. Right wins a tie.
//   - A panel taller than the screen is cut to the screen's height and scrolls: it is
//     given a scroll bar, which adds `scrollbar` pixels to its width.
//   - The GL windows (one row of them) keep their aspect and shrink, never grow, to the
//     space the panels leave; `keep_gl_size` (the user gave --size) keeps them as asked.
//   - The whole block is centred on the screen.
//   - Too many panels to leave the GL windows 30% of their size: the GL windows keep
//     that, the panels go at the right edge over them (`crowded`), still on screen.
// Every size and position is of a window's client area; `frame` is what the window
// manager adds around each one (title bar, borders), the same for every window.
#pragma once

#include <vector>

namespace slv::app {

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
  int right() const { return x + w; }
  int bottom() const { return y + h; }
  bool operator==(const Rect&) const = default;
};

struct Size {
  int w = 0, h = 0;
};

struct FrameExtents {
  int left = 0, top = 0, right = 0, bottom = 0;
};

struct LayoutInput {
  Rect screen;               // the work area of the monitor
  FrameExtents frame;        // decorations around every window
  std::vector<Size> gl;      // client sizes the GL windows ask for
  std::vector<Size> panels;  // client sizes the Tk toplevels ask for (reqwidth/height)
  int gap = 8;               // between two windows' frames
  int scrollbar = 16;        // width a scrolling panel gains
  bool keep_gl_size = false;
};

struct PanelPlace {
  Rect client;           // where its client area goes, and its size (cut when scrolling)
  bool scrolls = false;  // taller than the screen: give it a scroll bar
};

struct Layout {
  std::vector<Rect> gl;
  std::vector<PanelPlace> panels;
  bool panels_below = false;  // the rows-below arrangement won
  bool crowded = false;       // no room beside: panels over the GL windows (see .cpp)
};

Layout layout_windows(const LayoutInput& in);

// The rectangle a client rectangle occupies on screen with its frame.
Rect outer(const Rect& client, const FrameExtents& f);

}  // namespace slv::app
