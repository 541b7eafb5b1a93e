# slv_delaunay: the terrain node's algorithms: six Delaunay triangulations on the
# quad-edge kernel, moving-point repair by flips, Voronoi extraction, CONES/PLANES.
add_library(slv_delaunay STATIC dt_common.cpp dt_divide_conquer.cpp dt_flat_mesh.cpp dt_incremental.cpp
            dt_lift.cpp dt_repair.cpp voronoi.cpp site_surfaces.cpp)
target_include_directories(slv_delaunay PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_delaunay PUBLIC slv_hull slv_geom slv_quadedge glm::glm)
