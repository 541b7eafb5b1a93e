add_library(slv_scene STATIC
  basic_nodes.cpp constants.cpp container_node.cpp container_nodes.cpp draw_list.cpp facet_buffers.cpp fields.cpp
  frame_builder.cpp generalface_node.cpp geometry_node.cpp group_node.cpp node_factory.cpp
  mesh_node.cpp mesh_output.cpp literal_checks.cpp object_node.cpp point_cloud_nodes.cpp scene.cpp slot.cpp stats.cpp transform.cpp)
target_include_directories(slv_scene PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_scene PUBLIC slv_util slv_slf slv_quadedge slv_io slv_container slv_subdivision slv_offset slv_hull slv_delaunay slv_generalface glm::glm)
