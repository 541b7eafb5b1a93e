# Golden-image testing: slv_golden (image comparison, diff images, SLV_UPDATE_GOLDEN)
# for every golden test, and the renderer-level goldens in renderer/.
if(NOT TARGET slv_render)
  return()  # e.g. -DSLV_ONLY without app/render: nothing to compare
endif()
add_library(slv_golden STATIC golden_compare.cpp)
target_include_directories(slv_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slv_golden PUBLIC slv_render)

# Renderer-level goldens: headless OSMesa (+ EGL, + a GLFW window when there is a
# display). SLV_UPDATE_GOLDEN=1 ctest -R test_render_golden rewrites renderer/*.png.
if(TARGET slv_context)
  slv_add_gtest(NAME test_render_golden
                SOURCES test_render_golden.cpp test_png_compare.cpp test_meshes.cpp
                LIBS slv_golden slv_render slv_context slv_shaders
                LABELS golden)
  target_compile_definitions(test_render_golden PRIVATE
    SLV_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/renderer"
    SLV_GOLDEN_OUT="${CMAKE_CURRENT_BINARY_DIR}/golden-out")
endif()

# The ImGui overlay, headless.
if(TARGET slv_overlay AND TARGET slv_context)
  slv_add_gtest(NAME test_overlay
                SOURCES test_overlay.cpp test_meshes.cpp
                LIBS slv_overlay slv_render slv_context
                LABELS golden)
endif()
