# Every third-party dependency is found here, once, so the module CMakeLists only
# name targets. The package names are in scripts/setup.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(TCL REQUIRED)        # FindTCL gives variables, no target
find_package(glfw3 CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # stb_image (libstb-dev): texture bitmaps
find_package(CGAL CONFIG REQUIRED)
find_package(Boost REQUIRED)

# glad generates the OpenGL loader at build time (app/gl).
find_program(SLV_GLAD_EXECUTABLE NAMES glad)
if(NOT SLV_GLAD_EXECUTABLE)
  message(FATAL_ERROR "glad, the OpenGL loader generator, was not found: install the "
                      "Debian package python3-glad (scripts/setup --deps).")
endif()

# Tcl/Tk as imported targets so users write slv::tcl / slv::tk.
add_library(slv_tcl_lib INTERFACE)
target_include_directories(slv_tcl_lib INTERFACE ${TCL_INCLUDE_PATH})
target_link_libraries(slv_tcl_lib INTERFACE ${TCL_LIBRARY})
add_library(slv::tcl ALIAS slv_tcl_lib)
add_library(slv_tk_lib INTERFACE)
target_include_directories(slv_tk_lib INTERFACE ${TK_INCLUDE_PATH})
target_link_libraries(slv_tk_lib INTERFACE ${TK_LIBRARY})
add_library(slv::tk ALIAS slv_tk_lib)

# Dear ImGui: Debian ships a static library and the backend sources.
find_library(IMGUI_LIBRARY NAMES imgui REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
set(IMGUI_BACKEND_DIR /usr/share/doc/libimgui-dev/examples/backends)

# OpenSubdiv (oracle and benchmark peer only): its CMake config is broken in Debian.
find_library(OSD_CPU_LIBRARY NAMES osdCPU)
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h)
if(OSD_CPU_LIBRARY AND OSD_INCLUDE_DIR)
  add_library(slv_osd INTERFACE)
  target_include_directories(slv_osd SYSTEM INTERFACE ${OSD_INCLUDE_DIR})
  target_link_libraries(slv_osd INTERFACE ${OSD_CPU_LIBRARY})
  add_library(slv::opensubdiv ALIAS slv_osd)
endif()

# qhull (benchmark peer and test oracle only).
find_library(QHULL_R_LIBRARY NAMES qhull_r)
find_path(QHULL_INCLUDE_DIR libqhull_r/libqhull_r.h)
if(QHULL_R_LIBRARY AND QHULL_INCLUDE_DIR)
  add_library(slv_qhull INTERFACE)
  target_include_directories(slv_qhull SYSTEM INTERFACE ${QHULL_INCLUDE_DIR})
  target_link_libraries(slv_qhull INTERFACE ${QHULL_R_LIBRARY})
  add_library(slv::qhull ALIAS slv_qhull)
endif()

if(SLV_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SLV_BUILD_BENCH)
  find_package(benchmark QUIET)
endif()
