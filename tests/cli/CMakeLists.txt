# Command-line tests of the slideview binary, headless (no display needed, never
# skipped): each test_*.sh gets the binary and a work folder.
if(NOT TARGET slideview)
  return()
endif()
find_program(SLV_BASH bash REQUIRED)
file(GLOB cli_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.sh")
list(SORT cli_tests)
foreach(test_file IN LISTS cli_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  string(REGEX REPLACE "^test_" "" test_name "${test_name}")
  add_test(NAME cli_${test_name}
           COMMAND ${SLV_BASH} ${test_file} $<TARGET_FILE:slideview> ${CMAKE_CURRENT_BINARY_DIR}/${test_name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli_${test_name} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()
