# slv_generalface: CDT of polygons with holes, segment Voronoi, Euclidean offsets.
add_library(slv_generalface STATIC
  generalface.cpp
  planar_face.cpp
  tri2.cpp
  monotone.cpp
  insertion_cdt.cpp
  segment_voronoi.cpp
  offsets.cpp
  cones.cpp)
target_include_directories(slv_generalface PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_generalface PUBLIC slv_delaunay slv_quadedge slv_geom slv_util glm::glm
                      PRIVATE Boost::headers)
target_compile_options(slv_generalface PRIVATE ${SLV_THIRD_PARTY_WARNINGS_OFF})
