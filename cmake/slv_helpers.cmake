# Module directories add themselves: any immediate subdirectory of DIR that has a
# CMakeLists.txt is added, in sorted order. This keeps the module lists out of
# shared files, so adding a node family or a test group touches only its folder.
#
# -DSLV_ONLY="core;util;quadedge;tests;unit" configures only the named folders (at
# every level): handy while one module is being worked on. Empty = everything.
function(slv_wanted name out)
  if(SLV_ONLY AND NOT name IN_LIST SLV_ONLY)
    set(${out} FALSE PARENT_SCOPE)
  else()
    set(${out} TRUE PARENT_SCOPE)
  endif()
endfunction()

function(slv_add_module dir)
  get_filename_component(name "${dir}" NAME)
  slv_wanted(${name} ok)
  if(ok AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endfunction()

function(slv_add_subdirectories dir)
  file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS "${dir}/*")
  list(SORT children)
  foreach(child IN LISTS children)
    get_filename_component(name "${child}" NAME)
    slv_wanted(${name} ok)
    if(ok AND IS_DIRECTORY "${child}" AND EXISTS "${child}/CMakeLists.txt")
      add_subdirectory("${child}")
    endif()
  endforeach()
endfunction()

# A gtest executable registered with ctest. Usage:
#   slv_add_gtest(NAME test_quadedge SOURCES a.cpp b.cpp LIBS slv_quadedge [LABELS unit])
function(slv_add_gtest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}")
endfunction()
