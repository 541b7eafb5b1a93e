// Where frames go: an offscreen context (headless) or GLFW windows (interactive).
#pragma once

#include <memory>
#include <string>

#include "render/renderer.h"
#include "scene/draw_list.h"
#include "util/progress.h"

namespace slv::app {

class App;

class Display {
 public:
  virtual ~Display() = default;
  // Draws every window of the frame.
  virtual bool draw(const scene::Frame& frame, std::string* error) = 0;
  // Draws the first window of `frame` and writes it to a PNG file.
  virtual bool screenshot(const scene::Frame& frame, const std::string& path, std::string* error) = 0;
  // What is drawn besides the surfaces (the command line sets the start, keys toggle).
  virtual render::RenderToggles& render_toggles() = 0;
  // The frame as the windows show it: with each window's interactive camera (the
  // trackball, the crystal-ball view) applied, for exports of "what I see".
  virtual scene::Frame as_seen(const scene::Frame& frame) { return frame; }
  // A long evaluation is running (util/progress.h): pump the windows' events and show
  // the last picture with the progress panel, without reading the scene (it is half
  // evaluated). false: the user asked to cancel it (Esc, the panel's button, closing).
  virtual bool show_progress(const progress::Report&) { return true; }
  // The evaluation is over (done or cancelled): window titles back, redraw.
  virtual void end_progress() {}
};

// Offscreen (OSMesa or EGL). width/height 0 = each window's size hint.
std::unique_ptr<Display> make_headless_display(const std::string& backend, int width, int height,
                                               bool verbose, std::string* error);

}  // namespace slv::app
