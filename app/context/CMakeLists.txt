# GL contexts: headless (OSMesa, EGL surfaceless) and GLFW windows, plus reading the
# framebuffer back. Every context loads GL through glad with its own get-proc-address.
#
# Link order matters (design.md 6): if libGL's gl* symbols came before OSMesa's, OSMesa
# would silently draw nothing. We never link libGL: GL is reached only through glad's
# pointers, libEGL is the glvnd dispatcher (no gl* exports), and GLFW dlopens libGL
# itself only when a window is created.
add_library(slv_context STATIC
  osmesa_context.cpp
  egl_context.cpp
  headless_context.cpp
  glfw_window.cpp
  read_pixels.cpp
  gl_loader.cpp)
target_include_directories(slv_context PUBLIC ${PROJECT_SOURCE_DIR}/app)
# libEGL itself, not OpenGL::EGL: that target also drags in glvnd's libOpenGL, whose
# gl* exports we neither need nor want next to OSMesa's.
if(OPENGL_egl_LIBRARY)
  set(SLV_EGL_LIB ${OPENGL_egl_LIBRARY})
else()
  set(SLV_EGL_LIB OpenGL::EGL)
endif()
target_include_directories(slv_context PRIVATE ${OPENGL_EGL_INCLUDE_DIRS})
target_link_libraries(slv_context PUBLIC slv_gl PRIVATE PkgConfig::OSMESA ${SLV_EGL_LIB} glfw)
