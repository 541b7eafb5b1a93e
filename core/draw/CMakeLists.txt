# slv_draw: the buffers the renderer draws (plain data, no GL) and the two writers of
# them: the tessellator of a qe::Mesh and the triangulator of a facet list. It sits
# below the algorithms and the scene: both hand their results to the renderer in it.
add_library(slv_draw STATIC tessellate.cpp facet_buffers.cpp)
target_include_directories(slv_draw PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_draw PUBLIC slv_quadedge slv_util glm::glm Threads::Threads)
