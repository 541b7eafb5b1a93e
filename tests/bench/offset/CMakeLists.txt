# bench_offset: the offset node on a 100k-facet torus and an open ribbon; the peer for
# the self-intersection count is CGAL's Polygon_mesh_processing::self_intersections.
add_executable(bench_offset bench_offset.cpp cgal_self_intersections.cpp)
target_link_libraries(bench_offset PRIVATE slv_offset slv_quadedge CGAL::CGAL)
set_source_files_properties(cgal_self_intersections.cpp PROPERTIES COMPILE_OPTIONS
                            "${SLV_THIRD_PARTY_WARNINGS_OFF}")
