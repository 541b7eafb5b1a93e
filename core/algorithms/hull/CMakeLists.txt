# slv_hull: the convexhull node's algorithm (randomized Quickhull on qe::Mesh) and the
# triangles-with-adjacency -> quad-edge writer that the Delaunay lift also uses.
add_library(slv_hull STATIC flat_vertices.cpp hull.cpp triangle_mesh.cpp)
target_include_directories(slv_hull PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_hull PUBLIC slv_geom slv_quadedge glm::glm)
