# slv_container: what every container node shares: merging instanced pieces, dual,
# mirror, and the tessellation of a qe::Mesh into scene::MeshBuffers for the renderer.
add_library(slv_container STATIC merge.cpp dual.cpp mirror.cpp tessellate.cpp)
target_include_directories(slv_container PUBLIC ${PROJECT_SOURCE_DIR}/core)
# scene/draw_list.h is header-only data here (no link to slv_scene needed).
target_link_libraries(slv_container PUBLIC slv_quadedge glm::glm)
