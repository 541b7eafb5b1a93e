slv_add_gtest(NAME test_hull SOURCES test_hull.cpp LIBS slv_hull CGAL::CGAL)
set_source_files_properties(test_hull.cpp PROPERTIES COMPILE_OPTIONS
                            "${SLV_THIRD_PARTY_WARNINGS_OFF}")
