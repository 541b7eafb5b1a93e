add_library(slv_subdivision STATIC
  control_level.cpp
  crease.cpp
  face_origin.cpp
  level.cpp
  limit_normals.cpp
  primal_child_mesh.cpp
  refine_doo_sabin.cpp
  refine_primal.cpp
  refine_sqrt3.cpp
  scheme_butterfly.cpp
  scheme_catmull_clark.cpp
  scheme_loop.cpp
  scheme_triangle.cpp
  scheme_zorin.cpp
  level_mesh.cpp
  stencil_table.cpp
  subdivider.cpp
  triangle_neighbourhood.cpp)
target_include_directories(slv_subdivision PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_subdivision PUBLIC slv_quadedge slv_util glm::glm Threads::Threads)
target_compile_options(slv_subdivision PRIVATE -Wall -Wextra)
