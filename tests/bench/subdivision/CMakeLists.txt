# Subdivision vs OpenSubdiv (plain executable, not a ctest test): see docs/bench/subdivision.md.
if(TARGET slv::opensubdiv)
  add_executable(bench_subdivision bench_subdivision.cpp)
  target_link_libraries(bench_subdivision PRIVATE slv_subdivision slv::opensubdiv)
  target_compile_options(bench_subdivision PRIVATE -Wall -Wextra)
endif()
