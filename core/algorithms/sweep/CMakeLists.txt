# slv_sweep: the sweep node's algorithm (a cross-section swept along a sampled path:
# rotation-minimising or Frenet-like frames, caps, closing correction) and the
# cross-section generators. No scene code.
add_library(slv_sweep STATIC cross_section.cpp frames.cpp sweep.cpp)
target_include_directories(slv_sweep PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_sweep PUBLIC slv_quadedge glm::glm)
