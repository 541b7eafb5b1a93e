# The OpenGL 3.3 core renderer: draws a scene::Frame (core/scene/draw_list.h) into the
# current context (meshes and textures cached on the GPU), plus PNG reading/writing for
# screenshots and golden tests.
add_library(slv_render STATIC
  gl_program.cpp
  mesh_cache.cpp
  msaa_target.cpp
  renderer.cpp
  line_batch.cpp
  png_io.cpp
  texture_cache.cpp)
target_include_directories(slv_render PUBLIC ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_render PUBLIC slv_gl slv_shaders glm::glm PRIVATE PNG::PNG)
# projection_matrix() lives in core/scene/draw_list.cpp; use the scene library when it
# is configured, else compile that one file here (e.g. under -DSLV_ONLY).
if(TARGET slv_scene)
  target_link_libraries(slv_render PUBLIC slv_scene)
else()
  target_sources(slv_render PRIVATE ${PROJECT_SOURCE_DIR}/core/scene/draw_list.cpp)
endif()
