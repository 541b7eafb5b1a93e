// A GLFW window with a GL 3.3 core context for the interactive viewer. GLFW 3.3 has
// no null platform: without a display glfwInit fails, and glfw_available() turns that
// into a one-line reason so the caller can suggest --headless (exit 2).
#pragma once

#include <memory>
#include <string>

struct GLFWwindow;

namespace slv::context {

// Initialises GLFW once per process. false and the reason (e.g. "X11: The DISPLAY
// environment variable is missing") if there is no display.
bool glfw_available(std::string* why);
// Releases GLFW after the last window is gone (optional; safe to call twice).
void glfw_shutdown();

struct WindowOptions {
  std::string title = "slideview";
  int width = 800, height = 600;  // client size in screen coordinates
  // Upper-left corner as a fraction of the primary monitor's work area, as the
  // window statement's origin gives it; negative = let the window manager decide.
  float x_frac = -1.0f, y_frac = -1.0f;
  // Samples of the window's own framebuffer. 0 by default: the renderer draws with
  // 4x MSAA into its own FBO and resolves into the window, which then looks exactly
  // like a headless render (a multisampled window cannot be blitted into, and
  // llvmpipe under Xvfb advertises 4 samples without antialiasing).
  int samples = 0;
  bool vsync = true;
  bool visible = true;  // tests may keep windows hidden
};

class GlfwWindow {
 public:
  // nullptr and a reason on failure (no display, no 3.3 context).
  static std::unique_ptr<GlfwWindow> create(const WindowOptions& opt, std::string* error);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // Makes the context current and (re)loads glad through glfwGetProcAddress.
  bool make_current();
  void framebuffer_size(int* w, int* h) const;
  void swap();
  bool should_close() const;
  void set_title(const std::string& title);
  GLFWwindow* handle() const { return window_; }

 private:
  explicit GlfwWindow(GLFWwindow* w) : window_(w) {}
  GLFWwindow* window_ = nullptr;
  bool vsync_ = true;
};

// Pumps GLFW events for every window (non-blocking).
void poll_window_events();

}  // namespace slv::context
