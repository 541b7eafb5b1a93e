#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "overlay/overlay.h"

#include <imgui.h>

#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"

namespace slv::overlay {

Overlay::Overlay() = default;
Overlay::~Overlay() { shutdown(); }

bool Overlay::init(GLFWwindow* window, std::string* error) {
  if (initialised_) return true;
  if (!glCreateProgram) {
    if (error) *error = "overlay: OpenGL is not loaded (no current context?)";
    return false;
  }
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ctx_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // never write imgui.ini into the user's directory
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.92f;
  window_ = window;
  // With callbacks installed, ImGui chains to any the application set before.
  if (window_ && !ImGui_ImplGlfw_InitForOpenGL(window_, true)) {
    if (error) *error = "overlay: ImGui GLFW backend failed to initialise";
    ImGui::DestroyContext(ctx_);
    ctx_ = nullptr;
    ImGui::SetCurrentContext(previous);
    return false;
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    if (error) *error = "overlay: ImGui OpenGL3 backend failed to initialise";
    if (window_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(ctx_);
    ctx_ = nullptr;
    ImGui::SetCurrentContext(previous);
    return false;
  }
  initialised_ = true;
  return true;
}

void Overlay::shutdown() {
  if (!initialised_) return;
  ImGui::SetCurrentContext(ctx_);
  if (glDeleteProgram) ImGui_ImplOpenGL3_Shutdown();  // GL objects need a live context
  if (window_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(ctx_);
  ctx_ = nullptr;
  window_ = nullptr;
  initialised_ = false;
}

void Overlay::begin_frame(int fb_width, int fb_height, float dt_seconds) {
  if (!initialised_) return;
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  ImGui_ImplOpenGL3_NewFrame();
  if (window_) {
    ImGui_ImplGlfw_NewFrame();  // display size, time and input from GLFW
  } else {
    io.DisplaySize = ImVec2(static_cast<float>(fb_width > 0 ? fb_width : 1),
                            static_cast<float>(fb_height > 0 ? fb_height : 1));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = dt_seconds > 0.0f ? dt_seconds : 1.0f / 60.0f;
  }
  ImGui::NewFrame();
  rects_.clear();
}

void Overlay::end_frame() {
  if (!initialised_) return;
  ImGui::SetCurrentContext(ctx_);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool Overlay::wants_mouse() const {
  if (!initialised_) return false;
  ImGui::SetCurrentContext(ctx_);
  return visible && ImGui::GetIO().WantCaptureMouse;
}

bool Overlay::wants_keyboard() const {
  if (!initialised_) return false;
  ImGui::SetCurrentContext(ctx_);
  return visible && ImGui::GetIO().WantCaptureKeyboard;
}

void Overlay::set_mouse(float x, float y, bool left_down) {
  if (!initialised_) return;
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(x, y);
  io.MouseDown[0] = left_down;
}

void Overlay::record(const char* label) {
  ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects_[label] = {a.x, a.y, b.x, b.y};
}

bool Overlay::widget_rect(const std::string& label, float rect[4]) const {
  auto it = rects_.find(label);
  if (it == rects_.end()) return false;
  for (int i = 0; i < 4; ++i) rect[i] = it->second[static_cast<size_t>(i)];
  return true;
}

}  // namespace slv::overlay
