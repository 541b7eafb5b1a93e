# Delaunay benchmark: each of our six types (FLOAT) vs CGAL Delaunay_triangulation_2
# (Epick, range insertion), and the moving-terrain repair. Plain executable.
add_executable(bench_delaunay bench_delaunay.cpp)
target_link_libraries(bench_delaunay PRIVATE slv_delaunay CGAL::CGAL)
set_source_files_properties(bench_delaunay.cpp PROPERTIES COMPILE_OPTIONS
                            "${SLV_THIRD_PARTY_WARNINGS_OFF}")
