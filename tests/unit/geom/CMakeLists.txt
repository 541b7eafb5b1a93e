slv_add_gtest(NAME test_geom SOURCES test_predicates.cpp LIBS slv_geom CGAL::CGAL)
set_source_files_properties(test_predicates.cpp PROPERTIES COMPILE_OPTIONS
                            "${SLV_THIRD_PARTY_WARNINGS_OFF}")
