slv_add_gtest(NAME test_io SOURCES io_test.cpp LIBS slv_io LABELS unit)
