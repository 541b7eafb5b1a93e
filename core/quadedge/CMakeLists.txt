# slv_quadedge: the quad-edge kernel (mesh.h), the soup builder, traversal and checks.
add_library(slv_quadedge STATIC mesh.cpp builder.cpp checks.cpp)
target_include_directories(slv_quadedge PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_quadedge PUBLIC glm::glm slv_util)
