slv_add_gtest(NAME test_offset
  SOURCES offset_counts_test.cpp offset_geometry_test.cpp self_intersection_test.cpp
  LIBS slv_offset slv_quadedge LABELS unit)
