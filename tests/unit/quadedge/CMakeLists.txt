slv_add_gtest(NAME test_quadedge
  SOURCES algebra_test.cpp builder_test.cpp repair_test.cpp
  LIBS slv_quadedge LABELS unit)
add_test(NAME mesh_access_users COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_access_users.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(mesh_access_users PROPERTIES LABELS unit)
