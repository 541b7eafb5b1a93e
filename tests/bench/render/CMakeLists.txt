# Renderer frame times headless (OSMesa/llvmpipe): the cached path against the naive
# "upload everything every frame" peer. A plain executable, not a ctest test.
if(TARGET slv_render AND TARGET slv_context)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE slv_render slv_context)
endif()
