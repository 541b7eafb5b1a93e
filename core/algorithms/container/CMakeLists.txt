# slv_container: what every container node shares: merging instanced pieces, dual,
# mirror.
add_library(slv_container STATIC merge.cpp dual.cpp mirror.cpp)
target_include_directories(slv_container PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_container PUBLIC slv_quadedge glm::glm)
