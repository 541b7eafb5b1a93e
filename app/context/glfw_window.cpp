#include <glad/gl.h>  // before GLFW so that it does not include the system GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "context/gl_loader.h"
#include "context/glfw_window.h"

namespace slv::context {
namespace {

std::string g_last_error;  // GLFW reports errors through a callback, not return values
bool g_initialised = false;

void on_glfw_error(int /*code*/, const char* description) {
  g_last_error = description ? description : "unknown GLFW error";
}

}  // namespace

bool glfw_available(std::string* why) {
  if (g_initialised) return true;
  glfwSetErrorCallback(on_glfw_error);
  g_last_error.clear();
  if (!glfwInit()) {
    if (why) *why = "no display: " + (g_last_error.empty() ? std::string("glfwInit failed")
                                                            : g_last_error);
    return false;
  }
  g_initialised = true;
  return true;
}

void glfw_shutdown() {
  if (g_initialised) glfwTerminate();
  g_initialised = false;
}

std::unique_ptr<GlfwWindow> GlfwWindow::create(const WindowOptions& opt, std::string* error) {
  if (!glfw_available(error)) return nullptr;
  if (opt.width <= 0 || opt.height <= 0 || opt.width > 16384 || opt.height > 16384) {
    if (error) *error = "window size out of range";
    return nullptr;
  }
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SAMPLES, opt.samples > 0 ? opt.samples : 0);
  glfwWindowHint(GLFW_VISIBLE, opt.visible ? GLFW_TRUE : GLFW_FALSE);
  g_last_error.clear();
  GLFWwindow* w = glfwCreateWindow(opt.width, opt.height, opt.title.c_str(), nullptr, nullptr);
  if (!w) {
    if (error) *error = "could not create a window: " + g_last_error;
    return nullptr;
  }
  std::unique_ptr<GlfwWindow> win(new GlfwWindow(w));
  win->vsync_ = opt.vsync;
  if (opt.x_frac >= 0.0f && opt.y_frac >= 0.0f) {
    if (GLFWmonitor* m = glfwGetPrimaryMonitor()) {
      int mx = 0, my = 0, mw = 0, mh = 0;
      glfwGetMonitorWorkarea(m, &mx, &my, &mw, &mh);
      if (mw > 0 && mh > 0)
        glfwSetWindowPos(w, mx + static_cast<int>(opt.x_frac * static_cast<float>(mw)),
                         my + static_cast<int>(opt.y_frac * static_cast<float>(mh)));
    }
  }
  if (!win->make_current()) {
    if (error) *error = "could not load OpenGL in the window's context";
    return nullptr;
  }
  return win;
}

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
}

bool GlfwWindow::make_current() {
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(vsync_ ? 1 : 0);
  return load_gl(GlLoader::Glfw);
}

void GlfwWindow::framebuffer_size(int* w, int* h) const { glfwGetFramebufferSize(window_, w, h); }
void GlfwWindow::swap() { glfwSwapBuffers(window_); }
bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) != 0; }
void GlfwWindow::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void poll_window_events() {
  if (g_initialised) glfwPollEvents();
}

}  // namespace slv::context
