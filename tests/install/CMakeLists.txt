# `cmake --install` into a temporary prefix, then the installed binary renders an
# installed example from another folder, finding its Tcl library beside itself.
if(TARGET slideview)
  add_test(NAME install_prefix
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR})
  set_tests_properties(install_prefix PROPERTIES LABELS unit TIMEOUT 120)
endif()
