# Dear ImGui overlay (F1): scene tree, inspector, statistics, diagnostics, render
# toggles, screenshot button. Debian's prebuilt ImGui OpenGL3 backend cannot load GL
# under OSMesa (design.md 6), so the two backend sources Debian ships are compiled here
# with IMGUI_IMPL_OPENGL_LOADER_CUSTOM and glad force-included. They come before
# ${IMGUI_LIBRARY} on the link line, so the archive's own copies are never pulled in.
# app/render is configured after this folder (alphabetical order), so ask whether it
# will be, rather than whether its target exists yet.
slv_wanted(render SLV_RENDER_WANTED)
if(NOT SLV_RENDER_WANTED)
  return()
endif()
set(SLV_IMGUI_BACKENDS ${IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp
                       ${IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp)
add_library(slv_overlay STATIC overlay.cpp overlay_panels.cpp overlay_progress.cpp ${SLV_IMGUI_BACKENDS})
target_include_directories(slv_overlay PUBLIC ${PROJECT_SOURCE_DIR}/app ${IMGUI_INCLUDE_DIR})
target_include_directories(slv_overlay PRIVATE ${IMGUI_INCLUDE_DIR}/backends)
target_compile_definitions(slv_overlay PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
# Third-party sources: glad provides the GL declarations; their warnings are not ours.
set_source_files_properties(${SLV_IMGUI_BACKENDS} PROPERTIES
  COMPILE_OPTIONS "-include;glad/gl.h;-w")
# Debian's libimgui.a leaves stb_truetype / stb_rect_pack to libstb.
find_library(SLV_STB_LIBRARY NAMES stb)
target_link_libraries(slv_overlay PUBLIC slv_render slv_gl PRIVATE glfw ${IMGUI_LIBRARY})
if(SLV_STB_LIBRARY)
  target_link_libraries(slv_overlay PRIVATE ${SLV_STB_LIBRARY})
endif()
