// The Dear ImGui overlay over a small data interface: the application fills an
// OverlayModel each frame (what to show, where the render toggles live) and reads back
// what the user asked for (selection, field edits, a screenshot). Works in a GLFW
// window (mouse and keyboard through ImGui's GLFW backend) and headless (the caller
// sets the display size; tests inject the mouse).
//
//   overlay.init(window_or_nullptr, &err);
//   per frame, after Renderer::draw into the final framebuffer:
//     overlay.begin_frame(fb_w, fb_h, dt);  overlay.build(model);  overlay.end_frame();
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "render/renderer.h"

struct GLFWwindow;
struct ImGuiContext;

namespace slv::overlay {

struct TreeEntry {
  std::string id;     // node id (selection key)
  std::string label;  // e.g. "group gCube" / "instance iCube1" / "mesh oTet"
  int depth = 0;      // nesting (tree in pre-order)
};

struct Field {
  std::string name, value;
  bool dynamic = false;   // a { Tcl } value: shown with its source, not editable
  std::string source;     // the Tcl source of a dynamic value
  bool editable = false;  // constant fields the application accepts edits for
};

struct NodeStats {
  std::string id, type;
  size_t vertices = 0, edges = 0, facets = 0, boundary_edges = 0;
  uint64_t topology_builds = 0, geometry_updates = 0;
  double topology_ms = 0.0, geometry_ms = 0.0;
};

struct OverlayModel {
  // Shown (filled by the application every frame).
  std::vector<TreeEntry> tree;
  std::vector<Field> fields;               // of `selected`
  std::vector<NodeStats> stats;
  double frame_ms = 0.0;
  double fps = 0.0;                        // redraws per second (0: not measured)
  std::vector<std::string> diagnostics;    // "file:line:col: error: message"
  std::vector<std::string> key_help;       // "w  wireframe overlay", ...
  render::RenderToggles* toggles = nullptr;  // edited in place by the checkboxes
  // In/out.
  std::string selected;                    // node shown in the inspector
  // Out: cleared at the start of build(), set while building.
  bool screenshot_requested = false;
  struct Edit {
    std::string node, field, value;
  };
  std::vector<Edit> edits;                 // constant fields changed in the inspector
};

// A long evaluation's progress (util/progress.h's Report, as shown).
struct ProgressView {
  std::string subject, stage;
  double fraction = -1;  // -1: no count
  double seconds = 0;
};

class Overlay {
 public:
  Overlay();
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // `window` = nullptr for headless use. Needs the GL context current.
  bool init(GLFWwindow* window, std::string* error);
  void shutdown();
  void begin_frame(int fb_width, int fb_height, float dt_seconds);
  void build(OverlayModel& model);
  // Renders into the currently bound framebuffer.
  void end_frame();
  // Between begin_frame and end_frame, visible or not: the progress panel of a long
  // evaluation (overlay_progress.cpp). Returns true when its Cancel button was clicked.
  bool build_progress(const ProgressView& p);
  // Likewise: a notice at the top (a reload that kept the last good scene, and why).
  void build_notice(const std::string& text);

  bool visible = true;  // F1
  // True while ImGui wants the mouse / keyboard (the camera should then ignore them).
  bool wants_mouse() const;
  bool wants_keyboard() const;

  // Headless input (tests, scripts): mouse position in framebuffer pixels, button 0.
  void set_mouse(float x, float y, bool left_down);
  // Screen rectangle (x0, y0, x1, y1) of a labelled widget in the last built frame,
  // e.g. "Wireframe overlay" or "Screenshot"; false if it was not drawn.
  bool widget_rect(const std::string& label, float rect[4]) const;

 private:
  void record(const char* label);
  ImGuiContext* ctx_ = nullptr;
  GLFWwindow* window_ = nullptr;
  bool initialised_ = false;
  std::map<std::string, std::string> edit_buffers_;  // node.field -> text in the box
  std::string editing_;                              // the key being typed in, if any
  std::map<std::string, std::array<float, 4>> rects_;
  friend struct Panels;
};

}  // namespace slv::overlay
