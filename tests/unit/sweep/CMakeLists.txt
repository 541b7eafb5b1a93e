slv_add_gtest(NAME test_sweep
  SOURCES sweep_counts_test.cpp sweep_frames_test.cpp sweep_geometry_test.cpp sweep_controls_test.cpp
  LIBS slv_sweep slv_quadedge LABELS unit)
