# slv_tcl: the Tcl embedding (interpreter per scene, SLF_ constants, the `slide`
# command, dynamic values). tcl/lib holds the Tcl packages; the build points the
# interpreter at the source folder (SLV_TCL_LIB_DIR overrides at run time).
add_library(slv_tcl STATIC session.cpp set_watch.cpp slide_command.cpp tcl_engine.cpp)
target_include_directories(slv_tcl PUBLIC ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR})
target_link_libraries(slv_tcl PUBLIC slv_scene slv_slf slv::tcl slv::tk)
target_compile_definitions(slv_tcl PRIVATE SLV_TCL_LIB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lib")
