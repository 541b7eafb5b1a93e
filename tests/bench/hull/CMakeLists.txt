# Hull benchmark: our Quickhull vs qhull (libqhull_r) and CGAL convex_hull_3.
if(TARGET slv::qhull)
  add_executable(bench_hull bench_hull.cpp)
  target_link_libraries(bench_hull PRIVATE slv_hull slv::qhull CGAL::CGAL)
  set_source_files_properties(bench_hull.cpp PROPERTIES COMPILE_OPTIONS
                              "${SLV_THIRD_PARTY_WARNINGS_OFF}")
endif()
