slv_add_gtest(NAME test_generalface
  SOURCES cdt_test.cpp voronoi_test.cpp offset_test.cpp
  LIBS slv_generalface slv_quadedge slv_geom
  LABELS unit)
