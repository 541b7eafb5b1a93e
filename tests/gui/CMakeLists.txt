# GUI tests: slideview in real GLFW windows with real Tk, under an X server (scripts/test
# runs ctest inside `xvfb-run -a`). Each test is a bash script (test_*.sh) that starts
# the viewer, drives it with a --script Tcl file and/or X tools (xdotool, ImageMagick's
# import and compare), and checks what it sees.
#
# Without DISPLAY a test exits 77 (ctest: skipped), unless SLV_GUI_REQUIRED=1 (set by
# scripts/test), in which case a missing display is a failure: CI cannot silently skip
# these. test_no_display.sh needs no display and never skips.
if(NOT TARGET slideview)
  message(STATUS "gui tests: no slideview target configured, not registered")
  return()
endif()
find_program(SLV_BASH bash REQUIRED)

file(GLOB gui_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.sh")
list(SORT gui_tests)
foreach(test_file IN LISTS gui_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  string(REGEX REPLACE "^test_" "" test_name "${test_name}")
  set(work "${CMAKE_CURRENT_BINARY_DIR}/${test_name}")
  add_test(NAME gui_${test_name}
           COMMAND ${SLV_BASH} ${test_file} $<TARGET_FILE:slideview> ${work}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # RUN_SERIAL: the idle-CPU and screenshot tests measure the viewer, and several
  # viewers at once on a 2-core machine would make each other miss their frames.
  set_tests_properties(gui_${test_name} PROPERTIES
    LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE
    ENVIRONMENT "SLV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
