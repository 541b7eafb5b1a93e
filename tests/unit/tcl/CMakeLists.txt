slv_add_gtest(NAME test_tcl SOURCES test_tcl.cpp LIBS slv_tcl LABELS unit)
target_compile_definitions(test_tcl PRIVATE SLV_TCL_LIB_DIR="${PROJECT_SOURCE_DIR}/tcl/lib")
