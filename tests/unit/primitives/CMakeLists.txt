slv_add_gtest(NAME test_primitives SOURCES test_primitives.cpp LIBS slv_primitives slv_quadedge LABELS unit)
