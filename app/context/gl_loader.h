// glad's function pointers are process-wide, but each kind of context hands out its
// own entry points (OSMesa's, glvnd's through EGL, GLX's through GLFW). Contexts call
// load_gl(kind) when they become current; it reloads only when the kind changes, so
// switching between two windows costs nothing and switching to OSMesa after a window
// is still correct.
#pragma once

namespace slv::context {

enum class GlLoader { None, OSMesa, Egl, Glfw };

// Loads glad with the loader of `kind` unless it is already loaded with it.
bool load_gl(GlLoader kind);
// Forget the loaded kind (e.g. after the process's last context of that kind died).
void forget_gl_loader();

}  // namespace slv::context
