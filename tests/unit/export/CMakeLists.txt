slv_add_gtest(NAME test_scene_export SOURCES test_scene_export.cpp test_frame_pattern.cpp test_rib.cpp
              LIBS slv_export LABELS unit)
target_include_directories(test_scene_export PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/scene)  # scene_fixture.h
# The RIB checker as a program, and whole scenes exported as RIB checked with it.
add_executable(rib_check rib_check_main.cpp)
if(TARGET slideview)
  add_test(NAME rib_scenes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_rib_scenes.sh $<TARGET_FILE:slideview>
                                   $<TARGET_FILE:rib_check> ${CMAKE_CURRENT_BINARY_DIR}/rib_scenes)
  set_tests_properties(rib_scenes PROPERTIES LABELS unit TIMEOUT 300)
endif()
