# The slideview executable: command line, the frame loop, headless and windowed displays.
add_executable(slideview main.cpp cli.cpp app.cpp headless_display.cpp window_loop.cpp camera_control.cpp overlay_model.cpp)
target_include_directories(slideview PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slideview PRIVATE slv_tcl slv_scene slv_render slv_context glfw Threads::Threads)
target_compile_definitions(slideview PRIVATE SLV_VERSION="${PROJECT_VERSION}")
# The Dear ImGui overlay lives in app/overlay, configured after this folder.
function(slv_link_overlay)
  if(TARGET slv_overlay)
    target_link_libraries(slideview PRIVATE slv_overlay)
    target_compile_definitions(slideview PRIVATE SLV_HAVE_OVERLAY=1)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL slv_link_overlay)
