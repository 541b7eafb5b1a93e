# slv_scene: the scene framework (Node and its refresh skeleton, slots and fields,
# instances, the scene and its frame flattening) and, in nodes/, one file pair per
# statement kind (picked up by the glob: adding a kind touches no list here).
file(GLOB SLV_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*.cpp)
add_library(slv_scene STATIC
  container_node.cpp draw_list.cpp field_values.cpp fields.cpp frame_builder.cpp geometry_node.cpp instances.cpp
  literal_checks.cpp mesh_output.cpp node_factory.cpp path.cpp print_check.cpp scene.cpp slot.cpp
  stats.cpp
  texture_images.cpp
  transform.cpp
  ${SLV_NODE_SOURCES})
target_include_directories(slv_scene PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_scene PUBLIC slv_util slv_slf slv_quadedge slv_io slv_draw slv_container slv_subdivision
                      slv_offset slv_hull slv_delaunay slv_generalface slv_primitives slv_curves slv_sweep glm::glm)
