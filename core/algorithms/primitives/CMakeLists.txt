# slv_primitives: the parametric primitives (sphere, cylinder, cone, disk, ring, torus)
# as surfaces of revolution written to qe::Mesh through the builder.
add_library(slv_primitives STATIC primitives.cpp)
target_include_directories(slv_primitives PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_primitives PUBLIC slv_quadedge glm::glm)
