#include "main/window_layout.h"

#include <algorithm>
#include <cmath>

namespace slv::app {

namespace {

// Panels arranged in a block: their outer rectangles relative to its top-left corner.
struct Block {
  std::vector<Rect> rel;
  int w = 0, h = 0;
};

// Top to bottom, a new column to the right when the next panel would pass `limit`.
Block in_columns(const std::vector<Size>& outs, int limit, int gap) {
  Block b;
  int x = 0, y = 0, col_w = 0;
  for (const Size& s : outs) {
    if (y > 0 && y + s.h > limit) {
      x += col_w + gap;
      y = 0;
      col_w = 0;
    }
    b.rel.push_back({x, y, s.w, s.h});
    col_w = std::max(col_w, s.w);
    b.w = std::max(b.w, x + col_w);
    b.h = std::max(b.h, y + s.h);
    y += s.h + gap;
  }
  return b;
}

// Left to right, a new row below when the next panel would pass `limit`: the columns
// of the panels with width and height exchanged, exchanged back.
Block in_rows(const std::vector<Size>& outs, int limit, int gap) {
  std::vector<Size> turned;
  for (const Size& s : outs) turned.push_back({s.h, s.w});
  Block b = in_columns(turned, limit, gap);
  for (Rect& r : b.rel) r = {r.y, r.x, r.h, r.w};
  std::swap(b.w, b.h);
  return b;
}

// The factor (at most 1) by which the GL windows, side by side, fit into region_w x
// region_h with their frames and gaps; 0 if nothing fits.
double fit_scale(const LayoutInput& in, int region_w, int region_h) {
  const int n = static_cast<int>(in.gl.size());
  long sum_w = 0;
  int max_h = 0;
  for (const Size& s : in.gl) {
    sum_w += s.w;
    max_h = std::max(max_h, s.h);
  }
  if (n == 0 || sum_w <= 0 || max_h <= 0) return 0.0;
  const double avail_w = region_w - n * (in.frame.left + in.frame.right) - (n - 1) * in.gap;
  const double avail_h = region_h - in.frame.top - in.frame.bottom;
  if (avail_w <= 0 || avail_h <= 0) return 0.0;
  return std::min({1.0, avail_w / static_cast<double>(sum_w), avail_h / static_cast<double>(max_h)});
}

}  // namespace

Rect outer(const Rect& c, const FrameExtents& f) {
  return {c.x - f.left, c.y - f.top, c.w + f.left + f.right, c.h + f.top + f.bottom};
}

Layout layout_windows(const LayoutInput& in) {
  const FrameExtents& f = in.frame;
  const int fw = f.left + f.right, fh = f.top + f.bottom;
  Layout out;
  // Each panel's outer size; one taller than the screen is cut to it and scrolls.
  std::vector<Size> outs;
  for (const Size& p : in.panels) {
    PanelPlace pp;
    pp.client = {0, 0, p.w, p.h};
    if (p.h + fh > in.screen.h) {
      pp.scrolls = true;
      pp.client.h = std::max(1, in.screen.h - fh);
      pp.client.w += in.scrollbar;
    }
    out.panels.push_back(pp);
    outs.push_back({pp.client.w + fw, pp.client.h + fh});
  }
  const int gap_after_gl = outs.empty() ? 0 : in.gap;
  const Block right = in_columns(outs, in.screen.h, in.gap);
  const Block below = in_rows(outs, in.screen.w, in.gap);
  const double s_right = fit_scale(in, in.screen.w - right.w - gap_after_gl, in.screen.h);
  const double s_below = fit_scale(in, in.screen.w, in.screen.h - below.h - gap_after_gl);
  out.panels_below = s_below > s_right;
  double s = std::max(out.panels_below ? s_below : s_right, 0.0);
  // So many panels that the GL windows would shrink below kMinScale beside them: keep
  // the GL windows at that scale (or the screen's), panels in columns at the right
  // edge, over the GL windows if need be. A usable GL window beats a tidy screen.
  constexpr double kMinScale = 0.3;
  if (s < kMinScale) {
    out.crowded = true;
    out.panels_below = false;
    s = std::min(kMinScale, fit_scale(in, in.screen.w, in.screen.h));
  }
  if (in.keep_gl_size) s = 1.0;
  const Block& panels = out.panels_below ? below : right;

  // The GL windows, shrunk alike (floor keeps them inside their region), in one row.
  int gl_row_w = 0, gl_h = 0;
  for (const Size& g : in.gl) {
    // (+1e-9: s = avail / w times w must give avail back, not avail - 1.)
    Rect c{0, 0, std::max(1, static_cast<int>(std::floor(g.w * s + 1e-9))),
           std::max(1, static_cast<int>(std::floor(g.h * s + 1e-9)))};
    out.gl.push_back(c);
    gl_row_w += (gl_row_w > 0 ? in.gap : 0) + c.w + fw;
    gl_h = std::max(gl_h, c.h + fh);
  }

  const int block_w = out.panels_below ? std::max(gl_row_w, panels.w) : gl_row_w + gap_after_gl + panels.w;
  const int block_h = out.panels_below ? gl_h + gap_after_gl + panels.h : std::max(gl_h, panels.h);
  const int x0 = in.screen.x + std::max(0, (in.screen.w - block_w) / 2);
  const int y0 = in.screen.y + std::max(0, (in.screen.h - block_h) / 2);

  int x = x0;
  for (Rect& c : out.gl) {
    c.x = x + f.left;
    c.y = y0 + f.top;
    x += c.w + fw + in.gap;
  }
  int px = out.panels_below ? x0 : x0 + gl_row_w + gap_after_gl;
  // Crowded, or --size wider than the room: the panels stay on the screen.
  if (px + panels.w > in.screen.right()) px = std::max(in.screen.x, in.screen.right() - panels.w);
  const int py = out.panels_below ? y0 + gl_h + gap_after_gl : y0;
  for (size_t i = 0; i < out.panels.size(); ++i) {
    Rect& c = out.panels[i].client;
    c.x = px + panels.rel[i].x + f.left;
    c.y = py + panels.rel[i].y + f.top;
    // Crowded: columns past the screen's right edge pile up against it instead.
    c.x = std::max(in.screen.x + f.left, std::min(c.x, in.screen.right() - f.right - c.w));
    c.y = std::max(in.screen.y + f.top, std::min(c.y, in.screen.bottom() - f.bottom - c.h));
  }
  return out;
}

}  // namespace slv::app
