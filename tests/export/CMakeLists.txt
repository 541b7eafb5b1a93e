# Whole-scene exports (core/export) end to end: POV-Ray renders the exported .pov of a
# scene and its silhouette must match slideview's own headless picture of the same
# view; assimp reads the .glb, .obj and .stl with the counts the --stats JSON implies;
# frame patterns write one file per frame; bad names fail with one line. Needs povray
# and assimp (assimp-utils), which scripts/setup installs.
if(NOT TARGET slideview)
  return()
endif()
find_program(SLV_BASH bash REQUIRED)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_export.sh)
foreach(check pov_render assimp_counts)
  foreach(scene demo octahedron)
    add_test(NAME export_${check}_${scene}
             COMMAND ${SLV_BASH} ${script} ${check} ${scene} $<TARGET_FILE:slideview> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/${check}_${scene})
    set_tests_properties(export_${check}_${scene} PROPERTIES LABELS unit TIMEOUT 180)
  endforeach()
endforeach()
foreach(check frame_sequence tcl_command bad_names)
  add_test(NAME export_${check}
           COMMAND ${SLV_BASH} ${script} ${check} - $<TARGET_FILE:slideview> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${check})
  set_tests_properties(export_${check} PROPERTIES LABELS unit TIMEOUT 180)
endforeach()
