slv_add_gtest(NAME test_texture SOURCES texcoord_test.cpp image_test.cpp
  LIBS slv_container slv_draw slv_io slv_primitives slv_sweep LABELS unit)
