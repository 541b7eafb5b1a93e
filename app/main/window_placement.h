// Applies the window layout (window_layout.h) to the real windows: the GL windows
// through GLFW, the scene's Tk toplevels through tcl/lib/tkcompat/panel_layout.tcl.
#pragma once

#include <string>
#include <vector>

struct GLFWwindow;
namespace slv::tcl {
class Session;
}

namespace slv::app {

// Moves (and, to fit, shrinks) the GL windows and the visible Tk toplevels so that none
// covers another and all lie inside the primary monitor's work area. Call once the GL
// windows are shown (their frame size is known then) and the panels are built. Nothing
// happens without real Tk or without a visible panel: the window statements' own
// origins stand then. Panels still titled with Tk's default (their widget name) are
// titled "SCENE_NAME: name". keep_gl_size: the user gave --size, which is kept.
// verbose prints the rectangles chosen.
void place_windows(tcl::Session& session, const std::vector<GLFWwindow*>& gl, const std::string& scene_name,
                   bool keep_gl_size, bool verbose);

}  // namespace slv::app
