# core/: no GL, no Tcl, no windowing. Each subfolder is one static library
# (slv_<folder>, e.g. slv_quadedge) with its own CMakeLists.txt.
slv_add_subdirectories(${CMAKE_CURRENT_SOURCE_DIR})
