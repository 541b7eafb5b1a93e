# slv_offset: the offset node's algorithms (angular, rounded, perforated) and the
# self-intersection count. triangle_intersection.cpp is the only CGAL translation unit.
add_library(slv_offset STATIC
  input_topology.cpp offset_geometry.cpp offset.cpp self_intersections.cpp
  triangle_intersection.cpp)
target_include_directories(slv_offset PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_offset PUBLIC slv_quadedge glm::glm PRIVATE CGAL::CGAL)
set_source_files_properties(triangle_intersection.cpp PROPERTIES COMPILE_OPTIONS
                            "${SLV_THIRD_PARTY_WARNINGS_OFF}")
