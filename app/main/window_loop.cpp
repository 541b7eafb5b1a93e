// The interactive viewer: one GLFW window per window statement, Tk in the same thread.
// Each iteration polls GLFW, drains Tcl/Tk events (bounded), advances SLF_TIME, runs the
// frame step and redraws the windows. When nothing is time-dependent and no input
// arrives, it waits for events instead of spinning, so an idle scene costs nothing.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <algorithm>
#include <filesystem>
#include <cstdio>
#include <map>
#include <memory>
#include <thread>

#include <glm/geometric.hpp>

#include "context/glfw_window.h"
#include "context/read_pixels.h"
#include "main/app.h"
#include "main/camera_control.h"
#include "main/display.h"
#include "main/overlay_model.h"
#include "main/window_placement.h"
#include "render/png_io.h"
#include "render/renderer.h"

namespace slv::app {

namespace {

struct ViewerWindow {
  std::string id;
  std::unique_ptr<context::GlfwWindow> window;
  render::Renderer renderer;
#ifdef SLV_HAVE_OVERLAY
  overlay::Overlay overlay;
#endif
  CameraControl camera;
  std::string title;  // "demo.slf (wDemo)"; a long evaluation's progress is appended
  std::string shown_notice;  // the notice drawn last (overlay_progress.cpp)
  bool framed = false;
  bool fit_requested = false;  // `f`: frame_all also fits pan and zoom
  bool closed = false;
};

class WindowDisplay : public Display {
 public:
  explicit WindowDisplay(App& app) : app_(app) {}
  ~WindowDisplay() override {
    for (auto& w : windows_)
      if (w->window && w->window->make_current()) {
#ifdef SLV_HAVE_OVERLAY
        w->overlay.shutdown();
#endif
        w->renderer.release();
      }
    windows_.clear();
    context::glfw_shutdown();
  }

  render::RenderToggles toggles;
  bool overlay_visible = false;  // F1
  bool paused = false;
  bool dirty = true;  // input happened: redraw
  int shots = 0;
  std::string shot_dir;
  // A long evaluation is pumping events (show_progress): keys other than Esc/q/F1 and
  // the camera wait; Esc (or the panel's button) asks to cancel it.
  bool reload_requested = false;  // Ctrl+R
  bool redraw_again = false;      // the next loop iteration draws even if nothing changed
  bool in_progress = false;
  bool cancel_requested = false;
  std::chrono::steady_clock::time_point progress_ended{};

  bool ensure_windows(const scene::Frame& f, std::string* error) {
    for (const scene::WindowFrame& wf : f.windows) {
      if (find(wf.id)) continue;
      auto vw = std::make_unique<ViewerWindow>();
      vw->id = wf.id;
      context::WindowOptions o;
      // The scene's file name first (several scenes open at once stay apart), then the
      // window statement's id: "demo.slf (wDemo)".
      o.title = std::filesystem::path(app_.options().file).filename().string() + " (" + wf.id + ")";
      vw->title = o.title;
      o.width = app_.options().width > 0 ? app_.options().width : wf.width_hint;
      o.height = app_.options().height > 0 ? app_.options().height : wf.height_hint;
      o.x_frac = wf.origin_x;
      o.y_frac = wf.origin_y;
      vw->window = context::GlfwWindow::create(o, error);
      if (!vw->window) return false;
      vw->window->make_current();
      if (!vw->renderer.init(error)) return false;
      GLFWwindow* h = vw->window->handle();
      glfwSetWindowUserPointer(h, this);
      glfwSetKeyCallback(h, key_cb);
      glfwSetMouseButtonCallback(h, button_cb);
      glfwSetCursorPosCallback(h, move_cb);
      glfwSetScrollCallback(h, scroll_cb);
      glfwSetFramebufferSizeCallback(h, [](GLFWwindow* w, int, int) {
        static_cast<WindowDisplay*>(glfwGetWindowUserPointer(w))->dirty = true;
      });
      // Exposed again (a panel moved off it, a window manager uncovered it): redraw at
      // once, or the idle loop leaves the other window's ghost until the next input.
      glfwSetWindowRefreshCallback(h, [](GLFWwindow* w) {
        static_cast<WindowDisplay*>(glfwGetWindowUserPointer(w))->dirty = true;
      });
#ifdef SLV_HAVE_OVERLAY
      // After our callbacks, so ImGui chains to them.
      std::string oerr;
      if (!vw->overlay.init(h, &oerr)) std::fprintf(stderr, "slideview: overlay: %s\n", oerr.c_str());
      vw->overlay.visible = overlay_visible;
#endif
      windows_.push_back(std::move(vw));
    }
    return true;
  }

  ViewerWindow* find(const std::string& id) {
    for (auto& w : windows_)
      if (w->id == id) return w.get();
    return nullptr;
  }
  ViewerWindow* find(GLFWwindow* h) {
    for (auto& w : windows_)
      if (w->window && w->window->handle() == h) return w.get();
    return nullptr;
  }

  bool all_closed() const {
    for (auto& w : windows_)
      if (!w->closed) return false;
    return !windows_.empty();
  }

  // The frame with each window's interactive camera applied.
  scene::WindowFrame adjusted(const scene::WindowFrame& wf, ViewerWindow& vw) {
    scene::WindowFrame out = wf;
    if (!vw.framed) frame_all(wf, vw);
    for (scene::View& v : out.views) {
      v.view = vw.camera.apply(v.view);
      glm::mat4 inv = glm::inverse(v.view);
      v.eye = glm::vec3(inv[3]);
    }
    return out;
  }

  scene::Frame as_seen(const scene::Frame& f) override {
    scene::Frame out = f;
    for (scene::WindowFrame& wf : out.windows)
      if (ViewerWindow* vw = find(wf.id)) wf = adjusted(wf, *vw);
    return out;
  }

  void frame_all(const scene::WindowFrame& wf, ViewerWindow& vw) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const scene::View& v : wf.views)
      for (const scene::DrawItem& it : v.items) {
        if (it.lines) {  // a curve
          for (const glm::vec3& p : it.lines->points) {
            glm::vec3 w = glm::vec3(it.model * glm::vec4(p, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
          }
          continue;
        }
        if (!it.mesh) continue;
        for (int i = 0; i < 8; ++i) {
          glm::vec3 c((i & 1) ? it.mesh->bbox_max.x : it.mesh->bbox_min.x,
                      (i & 2) ? it.mesh->bbox_max.y : it.mesh->bbox_min.y,
                      (i & 4) ? it.mesh->bbox_max.z : it.mesh->bbox_min.z);
          glm::vec3 w = glm::vec3(it.model * glm::vec4(c, 1.0f));
          lo = glm::min(lo, w);
          hi = glm::max(hi, w);
        }
      }
    // What is drawn over the surfaces counts too: a subdivision's control mesh is
    // larger than its limit surface, and `f` left it cut off. Not the normals, nor the
    // Voronoi edges, whose unbounded cells reach far out of the scene.
    for (const scene::View& v : wf.views)
      for (const scene::Overlay& o : v.overlays) {
        if (!toggles.shows(o.kind) || o.kind == scene::OverlayKind::Normals ||
            o.kind == scene::OverlayKind::Voronoi)
          continue;
        for (const auto* pts : {&o.lines.points, &o.points.points})
          for (const glm::vec3& p : *pts) {
            const glm::vec3 w = glm::vec3(o.model * glm::vec4(p, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
          }
      }
    // Nothing drawn yet (the windows open before the first evaluation): frame again
    // at the next draw, when there is something to frame.
    const bool empty = lo.x > hi.x;
    if (empty) lo = hi = glm::vec3(0.0f);
    const glm::vec3 center = 0.5f * (lo + hi);
    const float radius = 0.5f * glm::length(hi - lo);
    vw.camera.set_center(center, radius);
    vw.framed = !empty;
    if (!vw.fit_requested || wf.views.empty() || !(radius > 0)) return;
    // `f` fits the whole scene into the first view: the centre onto the camera's axis
    // at its own depth, and the bounding sphere to 90% of the view's smaller half-size.
    vw.fit_requested = false;
    const scene::View& v = wf.views.front();
    int w = 0, h = 0;
    vw.window->framebuffer_size(&w, &h);
    const float aspect = w > 0 && h > 0 ? (v.w * w) / (v.h * h) : 1.0f;
    const glm::mat4 proj = scene::projection_matrix(v, aspect);
    const glm::mat4 cam = glm::inverse(v.view);
    const glm::vec3 eye(cam[3]), forward = -glm::normalize(glm::vec3(cam[2]));
    float depth = glm::dot(center - eye, forward);
    if (!(depth > 0)) depth = 3.0f * radius;  // the scene behind the camera: bring it in front
    const glm::vec3 on_axis = eye + forward * depth;
    const float per_unit = v.perspective ? depth : 1.0f;  // half-size = per_unit / P[i][i]
    const float half = std::min(per_unit / std::abs(proj[0][0]), per_unit / std::abs(proj[1][1]));
    vw.camera.frame(on_axis - center, std::clamp(0.9f * half / radius, 1e-4f, 1e4f));
  }

  render::RenderToggles& render_toggles() override { return toggles; }

  bool show_progress(const progress::Report& r) override {
    in_progress = true;
    context::poll_window_events();  // Esc, the Cancel button, closing, exposure
    update_closed();
    if (all_closed()) cancel_requested = true;
    char pct[32] = "";
    if (r.fraction >= 0) std::snprintf(pct, sizeof pct, " %.0f%%", 100.0 * r.fraction);
    for (auto& w : windows_) {
      if (w->closed) continue;
      w->window->set_title(w->title + " - " + (r.subject.empty() ? std::string("evaluating") : r.subject) + pct +
                           " (Esc cancels)");
      w->window->make_current();
      int fw = 0, fh = 0;
      w->window->framebuffer_size(&fw, &fh);
      if (fw <= 0 || fh <= 0) continue;
      w->renderer.show_last(fw, fh);  // not draw(): the scene is half evaluated
#ifdef SLV_HAVE_OVERLAY
      overlay::ProgressView pv{r.subject, r.stage, r.fraction, r.seconds};
      w->overlay.begin_frame(fw, fh, 1.0f / 25.0f);
      if (w->overlay.build_progress(pv)) cancel_requested = true;
      w->overlay.end_frame();
#endif
      w->window->swap();
    }
    return !cancel_requested;
  }

  void end_progress() override {
    if (!in_progress) return;
    in_progress = false;
    if (cancel_requested) progress_ended = std::chrono::steady_clock::now();
    cancel_requested = false;
    for (auto& w : windows_)
      if (!w->closed) w->window->set_title(w->title);
    dirty = true;
  }

  bool draw(const scene::Frame& f, std::string* error) override {
    if (!ensure_windows(f, error)) return false;
    // Redraws per second for the overlay, smoothed; a pause longer than a second
    // (idle) starts the measure again.
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last_draw_).count();
    last_draw_ = now;
    if (dt > 0 && dt < 1.0) fps_ = fps_ > 0 ? 0.9 * fps_ + 0.1 / dt : 1.0 / dt;
    for (const scene::WindowFrame& wf : f.windows) {
      ViewerWindow* vw = find(wf.id);
      if (!vw || vw->closed) continue;
      vw->window->make_current();
      int w = 0, h = 0;
      vw->window->framebuffer_size(&w, &h);
      if (w <= 0 || h <= 0) continue;
      scene::WindowFrame adj = adjusted(wf, *vw);
      vw->renderer.draw(adj, f, w, h, toggles);
      draw_overlay(*vw, w, h);
      vw->window->swap();
    }
    return true;
  }

  void draw_overlay(ViewerWindow& vw, int w, int h) {
#ifdef SLV_HAVE_OVERLAY
    vw.overlay.visible = overlay_visible;
    const std::string& notice = app_.reload_problem();
    if (!overlay_visible && notice.empty()) return;
    vw.overlay.begin_frame(w, h, 1.0f / 60.0f);
    if (!notice.empty()) {
      vw.overlay.build_notice(notice);
      // ImGui lays an auto-sized window out in its first frame and shows it from the
      // second: draw once more, or an idle window never shows a new notice.
      if (notice != vw.shown_notice) redraw_again = true;
    }
    vw.shown_notice = notice;
    if (!overlay_visible) {
      vw.overlay.end_frame();
      return;
    }
    fill_overlay_model(app_, model_);
    model_.toggles = &toggles;
    model_.fps = fps_;
    vw.overlay.build(model_);
    vw.overlay.end_frame();
    if (!model_.edits.empty()) {
      apply_overlay_edits(app_, model_);
      dirty = true;
    }
    if (model_.screenshot_requested) take_screenshot();
#else
    (void)vw; (void)w; (void)h;
#endif
  }

  void take_screenshot() {
    // The next free number: the folder is the user's own, where an earlier session's
    // screenshots may be.
    std::string path, err;
    std::error_code ec;
    do path = (std::filesystem::path(shot_dir) / ("slideview-" + std::to_string(++shots) + ".png")).string();
    while (std::filesystem::exists(path, ec) && shots < 100000);
    if (screenshot(app_.frame(), path, &err)) std::fprintf(stderr, "slideview: wrote %s\n", path.c_str());
    else std::fprintf(stderr, "slideview: screenshot: %s\n", err.c_str());
  }

  bool overlay_wants_mouse(ViewerWindow* vw) const {
#ifdef SLV_HAVE_OVERLAY
    return vw && overlay_visible && vw->overlay.wants_mouse();
#else
    (void)vw;
    return false;
#endif
  }
  bool overlay_wants_keyboard(ViewerWindow* vw) const {
#ifdef SLV_HAVE_OVERLAY
    return vw && overlay_visible && vw->overlay.wants_keyboard();
#else
    (void)vw;
    return false;
#endif
  }

  bool screenshot(const scene::Frame& f, const std::string& path, std::string* error) override {
    if (f.windows.empty()) {
      *error = "the scene has no window";
      return false;
    }
    if (!ensure_windows(f, error)) return false;
    ViewerWindow* vw = find(f.windows.front().id);
    vw->window->make_current();
    int w = 0, h = 0;
    vw->window->framebuffer_size(&w, &h);
    scene::WindowFrame adj = adjusted(f.windows.front(), *vw);
    vw->renderer.draw(adj, f, w, h, toggles);
    render::Image img;
    img.width = w;
    img.height = h;
    img.rgba = context::read_rgba(w, h);
    vw->window->swap();
    return render::write_png(path, img, error);
  }

  void export_crystal_ball(const scene::Frame& f) {
    for (const scene::WindowFrame& wf : f.windows) {
      ViewerWindow* vw = find(wf.id);
      if (!vw) continue;
      for (const scene::View& v : wf.views) {
        if (v.tcltag.empty()) continue;
        std::string p = "SLF_" + v.tcltag + "__";
        glm::vec3 a = vw->camera.axis();
        app_.session().set_var(p + "SCALE", std::to_string(vw->camera.scale()));
        app_.session().set_var(p + "AXIS_X", std::to_string(a.x));
        app_.session().set_var(p + "AXIS_Y", std::to_string(a.y));
        app_.session().set_var(p + "AXIS_Z", std::to_string(a.z));
        app_.session().set_var(p + "ANGLE", std::to_string(vw->camera.angle_degrees()));
      }
    }
  }

  // After a reload: windows whose statement is gone are hidden (closed); the others
  // keep their camera.
  void keep_windows_of(const scene::Frame& f) {
    for (auto& w : windows_) {
      bool still = false;
      for (const scene::WindowFrame& wf : f.windows) still = still || wf.id == w->id;
      if (!still && !w->closed) {
        w->closed = true;
        glfwHideWindow(w->window->handle());
      }
    }
    dirty = true;
  }

  // The panels beside the GL windows, not over them (window_placement.cpp).
  void place() {
    std::vector<GLFWwindow*> handles;
    for (auto& w : windows_) handles.push_back(w->window->handle());
    place_windows(app_.session(), handles, std::filesystem::path(app_.options().file).filename().string(),
                  app_.options().width > 0, app_.options().verbose);
    dirty = true;
  }

  void update_closed() {
    for (auto& w : windows_)
      if (!w->closed && w->window->should_close()) {
        w->closed = true;
        glfwHideWindow(w->window->handle());
      }
  }

 private:
  static WindowDisplay* self(GLFWwindow* w) { return static_cast<WindowDisplay*>(glfwGetWindowUserPointer(w)); }

  static void key_cb(GLFWwindow* h, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    WindowDisplay* d = self(h);
    ViewerWindow* vw = d->find(h);
    d->dirty = true;
    if (d->in_progress) {  // the scene is half evaluated: only stopping it
      if (key == GLFW_KEY_ESCAPE) d->cancel_requested = true;
      if (key == GLFW_KEY_Q) {
        d->cancel_requested = true;
        d->app_.request_exit(0);
      }
      return;
    }
    // An Esc pressed again just after one that cancelled an evaluation is not "quit".
    if (key == GLFW_KEY_ESCAPE &&
        std::chrono::steady_clock::now() - d->progress_ended < std::chrono::milliseconds(800))
      return;
    if (key != GLFW_KEY_F1 && d->overlay_wants_keyboard(vw)) return;  // typing into the overlay
    switch (key) {
      case GLFW_KEY_W: d->toggles.wireframe = !d->toggles.wireframe; break;
      case GLFW_KEY_C: d->toggles.control_meshes = !d->toggles.control_meshes; break;
      case GLFW_KEY_B: d->toggles.boundary = !d->toggles.boundary; break;
      case GLFW_KEY_N: d->toggles.normals = !d->toggles.normals; break;
      case GLFW_KEY_SPACE: d->paused = !d->paused; break;
      case GLFW_KEY_R:
        if (mods & GLFW_MOD_CONTROL) d->reload_requested = true;  // Ctrl+R: read the file again
        else d->app_.restart_time();
        break;
      case GLFW_KEY_S: d->take_screenshot(); break;
      case GLFW_KEY_F1: d->overlay_visible = !d->overlay_visible; break;
      case GLFW_KEY_F:  // fit: rotation centre, pan and zoom (frame_all)
        if (vw) {
          vw->framed = false;
          vw->fit_requested = true;
        }
        break;
      case GLFW_KEY_HOME:
        if (vw) vw->camera.reset();
        break;
      case GLFW_KEY_1: if (vw) vw->camera.mode = CameraMode::Cad; break;
      case GLFW_KEY_2: if (vw) vw->camera.mode = CameraMode::Explore; break;
      case GLFW_KEY_3: if (vw) vw->camera.mode = CameraMode::Fly; break;
      case GLFW_KEY_Q:
      case GLFW_KEY_ESCAPE: d->app_.request_exit(0); break;
      default: break;
    }
  }
  static void button_cb(GLFWwindow* h, int button, int action, int mods) {
    WindowDisplay* d = self(h);
    ViewerWindow* vw = d->find(h);
    if (!vw || d->in_progress) return;
    d->dirty = true;
    if (action == GLFW_PRESS && d->overlay_wants_mouse(vw)) return;
    if (action == GLFW_PRESS) {
      double x, y;
      int w, hh;
      glfwGetCursorPos(h, &x, &y);
      glfwGetWindowSize(h, &w, &hh);
      vw->camera.press(button == GLFW_MOUSE_BUTTON_LEFT ? 0 : 1, x, y, w, hh, (mods & GLFW_MOD_SHIFT) != 0);
    } else {
      vw->camera.release();
    }
    d->dirty = true;
  }
  static void move_cb(GLFWwindow* h, double x, double y) {
    WindowDisplay* d = self(h);
    ViewerWindow* vw = d->find(h);
    if (d->overlay_visible) d->dirty = true;  // hover feedback in the overlay
    if (!vw || !vw->camera.active() || d->in_progress) return;
    int w, hh;
    glfwGetWindowSize(h, &w, &hh);
    glm::mat4 view(1.0f);
    const scene::Frame& f = d->app_.frame();
    for (const auto& wf : f.windows)
      if (wf.id == vw->id && !wf.views.empty()) view = wf.views.front().view;
    vw->camera.move(x, y, w, hh, view);
    d->dirty = true;
  }
  static void scroll_cb(GLFWwindow* h, double, double dy) {
    WindowDisplay* d = self(h);
    ViewerWindow* vw = d->find(h);
    if (vw && !d->in_progress && !d->overlay_wants_mouse(vw)) vw->camera.scroll(dy);
    d->dirty = true;
  }

  App& app_;
  std::vector<std::unique_ptr<ViewerWindow>> windows_;
  std::chrono::steady_clock::time_point last_draw_{};
  double fps_ = 0.0;
#ifdef SLV_HAVE_OVERLAY
  overlay::OverlayModel model_;
#endif
};

}  // namespace

int App::run_windowed() {
  std::string why;
  if (!context::glfw_available(&why)) {
    std::fprintf(stderr, "slideview: %s; use --headless, e.g. slideview --headless -o out.png %s\n",
                 why.c_str(), options_.file.c_str());
    return 2;
  }
  // Window statements give origin and size as fractions of the screen.
  if (GLFWmonitor* mon = glfwGetPrimaryMonitor())
    if (const GLFWvidmode* mode = glfwGetVideoMode(mon)) {
      frame_options_.screen_width = mode->width;
      frame_options_.screen_height = mode->height;
    }
  auto owned = std::make_unique<WindowDisplay>(*this);
  WindowDisplay* wd = owned.get();
  wd->shot_dir = options_.start_dir;  // `s` writes where slideview was started (absolute)
  wd->toggles.boundary = options_.boundary;
  display_ = std::move(owned);
  std::string error;
  // The windows open before the first evaluation, so that a long one shows its
  // progress in them (the frame is built from the scene as loaded: nothing drawn yet).
  scene_->build_frame(frame_, frame_options_);
  if (!display_->draw(frame_, &error)) {
    std::fprintf(stderr, "slideview: %s\n", error.c_str());
    return finish(1);
  }
  wd->place();  // the panels exist (tclinit made them): beside the GL windows now
  step();
  if (!display_->draw(frame_, &error)) {
    std::fprintf(stderr, "slideview: %s\n", error.c_str());
    return finish(1);
  }
  for (const std::string& s : options_.scripts) {
    if (exit_requested_) break;
    session_->eval_file(s);
    print_new_diagnostics();
  }
  using clock = std::chrono::steady_clock;
  auto start = clock::now();
  double paused_at = 0.0;
  bool was_paused = false;
  auto last_stat = start;
  while (!exit_requested_ && !session_->exit_requested()) {
    bool busy = time_dependent_ || wd->dirty;
    if (busy) context::poll_window_events();
    else glfwWaitEventsTimeout(1.0 / 60.0);  // idle: sleep until input or the next Tk poll
    session_->process_events();
    wd->update_closed();
    if (wd->all_closed()) break;
    // SLF_TIME is wall time since the (re)start, frozen while paused.
    double now = std::chrono::duration<double>(clock::now() - start).count();
    if (wd->paused && !was_paused) paused_at = now;
    if (!wd->paused && was_paused) start += std::chrono::duration_cast<clock::duration>(
                                        std::chrono::duration<double>(now - paused_at));
    was_paused = wd->paused;
    if (frame_no_ == 0 && time_ > 0.0) start = clock::now();  // 'r' restarted time
    if (!wd->paused) set_time(std::chrono::duration<double>(clock::now() - start).count());
    // Reload on Ctrl+R, or when the file (or one it includes) changed on disk: looked
    // at twice a second (a stat per file).
    if (wd->reload_requested || clock::now() - last_stat > std::chrono::milliseconds(500)) {
      last_stat = clock::now();
      if (wd->reload_requested || sources_changed()) {
        wd->reload_requested = false;
        if (reload()) {
          step();
          wd->keep_windows_of(frame_);
          wd->place();  // the new scene's panels, beside the windows again
        }
        wd->dirty = true;
      }
    }
    size_t changed = step();
    if (changed == 0 && !wd->dirty && !time_dependent_) continue;  // nothing to redraw
    wd->export_crystal_ball(frame_);
    if (!display_->draw(frame_, &error)) {
      std::fprintf(stderr, "slideview: %s\n", error.c_str());
      break;
    }
    wd->dirty = wd->redraw_again;
    wd->redraw_again = false;
  }
  display_.reset();
  return finish(0);
}

}  // namespace slv::app
