#include "main/window_placement.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <tcl.h>

#include <cstdio>
#include <string>

#include "main/window_layout.h"
#include "tcl/session.h"

namespace slv::app {

namespace {

// The panel toplevels Tk would show: {path, requested client size}.
struct Panel {
  std::string path;
  Size size;
};

std::vector<Panel> panel_sizes(Tcl_Interp* ip) {
  std::vector<Panel> out;
  if (Tcl_EvalEx(ip, "::slv::panels::sizes", -1, TCL_EVAL_GLOBAL) != TCL_OK) return out;
  Tcl_Obj* res = Tcl_GetObjResult(ip);
  int n = 0;  // Tcl 8.6: no Tcl_Size
  Tcl_Obj** v = nullptr;
  if (Tcl_ListObjGetElements(ip, res, &n, &v) != TCL_OK) return out;
  for (int i = 0; i + 2 < n; i += 3) {
    int w = 0, h = 0;
    if (Tcl_GetIntFromObj(ip, v[i + 1], &w) != TCL_OK || Tcl_GetIntFromObj(ip, v[i + 2], &h) != TCL_OK) continue;
    out.push_back({Tcl_GetString(v[i]), {w, h}});
  }
  return out;
}

bool move_panel(Tcl_Interp* ip, const std::string& path, const PanelPlace& p, const FrameExtents& f) {
  Tcl_Obj* cmd = Tcl_NewListObj(0, nullptr);
  Tcl_IncrRefCount(cmd);
  Tcl_ListObjAppendElement(ip, cmd, Tcl_NewStringObj("::slv::panels::place", -1));
  Tcl_ListObjAppendElement(ip, cmd, Tcl_NewStringObj(path.c_str(), -1));
  Tcl_ListObjAppendElement(ip, cmd, Tcl_NewIntObj(p.client.x));
  Tcl_ListObjAppendElement(ip, cmd, Tcl_NewIntObj(p.client.y));
  Tcl_ListObjAppendElement(ip, cmd, Tcl_NewIntObj(f.left));
  Tcl_ListObjAppendElement(ip, cmd, Tcl_NewIntObj(f.top));
  if (p.scrolls) Tcl_ListObjAppendElement(ip, cmd, Tcl_NewIntObj(p.client.h));
  const bool ok = Tcl_EvalObjEx(ip, cmd, TCL_EVAL_GLOBAL) == TCL_OK;
  Tcl_DecrRefCount(cmd);
  return ok;
}

}  // namespace

void place_windows(tcl::Session& session, const std::vector<GLFWwindow*>& gl, const std::string& scene_name,
                   bool keep_gl_size, bool verbose) {
  if (session.tk_standin() || gl.empty()) return;
  Tcl_Interp* ip = session.interp();
  // Untitled panels (Tk shows the widget name, "ui") take the scene's file name, as
  // the GL windows do: several scenes open at once stay apart.
  Tcl_Obj* titles = Tcl_NewListObj(0, nullptr);
  Tcl_IncrRefCount(titles);
  Tcl_ListObjAppendElement(ip, titles, Tcl_NewStringObj("::slv::panels::titles", -1));
  Tcl_ListObjAppendElement(ip, titles, Tcl_NewStringObj(scene_name.c_str(), -1));
  Tcl_EvalObjEx(ip, titles, TCL_EVAL_GLOBAL);
  Tcl_DecrRefCount(titles);
  const std::vector<Panel> panels = panel_sizes(ip);
  if (panels.empty()) return;
  GLFWmonitor* mon = glfwGetPrimaryMonitor();
  if (!mon) return;

  LayoutInput in;
  glfwGetMonitorWorkarea(mon, &in.screen.x, &in.screen.y, &in.screen.w, &in.screen.h);
  if (in.screen.w <= 0 || in.screen.h <= 0) return;
  // The window manager decorates Tk's toplevels as it does the GL window.
  glfwGetWindowFrameSize(gl.front(), &in.frame.left, &in.frame.top, &in.frame.right, &in.frame.bottom);
  for (GLFWwindow* w : gl) {
    Size s;
    glfwGetWindowSize(w, &s.w, &s.h);
    in.gl.push_back(s);
  }
  for (const Panel& p : panels) in.panels.push_back(p.size);
  in.keep_gl_size = keep_gl_size;
  const Layout lay = layout_windows(in);
  if (lay.crowded)
    std::fprintf(stderr, "slideview: %zu panels leave no room beside the GL window on a %dx%d screen: "
                         "they overlap it\n", panels.size(), in.screen.w, in.screen.h);

  for (size_t i = 0; i < gl.size(); ++i) {
    const Rect& r = lay.gl[i];
    if (r.w != in.gl[i].w || r.h != in.gl[i].h) glfwSetWindowSize(gl[i], r.w, r.h);
    glfwSetWindowPos(gl[i], r.x, r.y);
    if (verbose)
      std::fprintf(stderr, "slideview: GL window %zu at %d,%d, %dx%d\n", i + 1, r.x, r.y, r.w, r.h);
  }
  for (size_t i = 0; i < panels.size(); ++i) {
    const PanelPlace& p = lay.panels[i];
    if (!move_panel(ip, panels[i].path, p, in.frame))
      std::fprintf(stderr, "slideview: placing panel %s: %s\n", panels[i].path.c_str(), Tcl_GetStringResult(ip));
    else if (verbose)
      std::fprintf(stderr, "slideview: panel %s at %d,%d, %dx%d%s\n", panels[i].path.c_str(), p.client.x,
                   p.client.y, p.client.w, p.client.h, p.scrolls ? ", scrolling" : "");
  }
  // The panels were mapped after the GL window, so a window manager gives one of them
  // the keyboard: hand it back to the GL window, where the viewer's keys (f, w, q...)
  // work, without the user having to click it first.
  Tcl_EvalEx(ip, "update idletasks", -1, TCL_EVAL_GLOBAL);
  glfwFocusWindow(gl.front());
}

}  // namespace slv::app
