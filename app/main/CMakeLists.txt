# The slideview executable: command line, the frame loop, headless and windowed displays.
add_executable(slideview main.cpp cli.cpp app.cpp mesh_scene.cpp headless_display.cpp window_loop.cpp window_layout.cpp
               window_placement.cpp camera_control.cpp overlay_model.cpp)
target_include_directories(slideview PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slideview PRIVATE slv_tcl slv_scene slv_export slv_render slv_context glfw Threads::Threads)
target_compile_definitions(slideview PRIVATE SLV_VERSION="${PROJECT_VERSION}")
# The Dear ImGui overlay lives in app/overlay, configured after this folder.
function(slv_link_overlay)
  if(TARGET slv_overlay)
    target_link_libraries(slideview PRIVATE slv_overlay)
    target_compile_definitions(slideview PRIVATE SLV_HAVE_OVERLAY=1)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL slv_link_overlay)
# `cmake --install build [--prefix P]`: the binary, its Tcl library where the binary
# looks for it (P/share/slideview/tcl/lib beside P/bin, tcl/session.cpp), the example
# scenes, the docs, a man page and a desktop entry.
include(GNUInstallDirs)
install(TARGETS slideview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tcl/lib/ DESTINATION ${CMAKE_INSTALL_DATADIR}/slideview/tcl/lib)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/slideview/scenes)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES slideview.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES slideview.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
