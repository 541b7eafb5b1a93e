slv_add_gtest(NAME test_container SOURCES merge_test.cpp dual_mirror_test.cpp tessellate_test.cpp
  LIBS slv_container slv_draw slv_io LABELS unit)
