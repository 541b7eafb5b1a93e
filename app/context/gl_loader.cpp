#include "context/gl_loader.h"

#include <glad/gl.h>  // before osmesa.h and GLFW
#include <GL/osmesa.h>
#include <EGL/egl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace slv::context {
namespace {

GlLoader g_loaded = GlLoader::None;

GLADapiproc osmesa_proc(const char* name) {
  return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name));
}
GLADapiproc egl_proc(const char* name) {
  return reinterpret_cast<GLADapiproc>(eglGetProcAddress(name));
}
GLADapiproc glfw_proc(const char* name) {
  return reinterpret_cast<GLADapiproc>(glfwGetProcAddress(name));
}

}  // namespace

bool load_gl(GlLoader kind) {
  if (kind == g_loaded && kind != GlLoader::None) return true;
  int ok = 0;
  switch (kind) {
    case GlLoader::OSMesa: ok = gladLoadGL(osmesa_proc); break;
    case GlLoader::Egl: ok = gladLoadGL(egl_proc); break;
    case GlLoader::Glfw: ok = gladLoadGL(glfw_proc); break;
    case GlLoader::None: break;
  }
  g_loaded = ok ? kind : GlLoader::None;
  return ok != 0;
}

void forget_gl_loader() { g_loaded = GlLoader::None; }

}  // namespace slv::context
