# Kernel benchmark: build_mesh vs CGAL Surface_mesh from the same 1M-facet soup, and
# the position-only tessellation update. A plain executable (not a ctest test).
add_executable(bench_kernel bench_kernel.cpp cgal_peer.cpp)
target_link_libraries(bench_kernel PRIVATE slv_container slv_draw)
target_link_libraries(bench_kernel PRIVATE CGAL::CGAL)
set_source_files_properties(cgal_peer.cpp PROPERTIES COMPILE_OPTIONS "${SLV_THIRD_PARTY_WARNINGS_OFF}")
