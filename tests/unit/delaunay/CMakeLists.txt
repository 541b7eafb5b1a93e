slv_add_gtest(NAME test_delaunay SOURCES test_delaunay.cpp test_voronoi_repair.cpp test_flat_mesh.cpp test_moving_degenerate.cpp LIBS slv_delaunay CGAL::CGAL)
set_source_files_properties(test_delaunay.cpp PROPERTIES COMPILE_OPTIONS
                            "${SLV_THIRD_PARTY_WARNINGS_OFF}")
