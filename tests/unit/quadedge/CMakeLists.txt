slv_add_gtest(NAME test_quadedge
  SOURCES algebra_test.cpp builder_test.cpp repair_test.cpp
  LIBS slv_quadedge LABELS unit)
