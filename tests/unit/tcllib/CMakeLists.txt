# Tests of the Tcl helper libraries (tcl/lib): plain tclsh scripts using tcltest and
# a fake `slide` command (testlib.tcl). No C++ involved, so nothing to build.
find_program(SLV_TCLSH NAMES tclsh8.6 tclsh)
if(NOT SLV_TCLSH)
  message(STATUS "tcllib tests: no tclsh found, not registered")
  return()
endif()

file(GLOB tcllib_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.tcl")
list(SORT tcllib_tests)
foreach(test_file IN LISTS tcllib_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  string(REGEX REPLACE "^test_" "" test_name "${test_name}")
  add_test(NAME tcllib_${test_name}
           COMMAND ${SLV_TCLSH} ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(tcllib_${test_name} PROPERTIES LABELS "unit;tcl" TIMEOUT 60)
endforeach()
# test_real_tk.tcl needs an X display; without one it exits with code 77.
if(TEST tcllib_real_tk)
  set_tests_properties(tcllib_real_tk PROPERTIES SKIP_RETURN_CODE 77 LABELS "unit;tcl;gui")
endif()
