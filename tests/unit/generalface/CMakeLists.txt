slv_add_gtest(NAME test_generalface
  SOURCES cdt_test.cpp voronoi_test.cpp offset_test.cpp cdt_oracle_test.cpp cgal_oracles.cpp
  LIBS slv_generalface slv_quadedge slv_geom CGAL::CGAL
  LABELS unit)
