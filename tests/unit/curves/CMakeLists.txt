slv_add_gtest(NAME test_curves SOURCES test_curves.cpp LIBS slv_curves LABELS unit)
