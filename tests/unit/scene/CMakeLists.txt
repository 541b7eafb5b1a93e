slv_add_gtest(NAME test_scene
              SOURCES test_transform.cpp test_scene_build.cpp test_dirty.cpp test_mesh_family.cpp test_declarations.cpp
                      test_primitive_nodes.cpp test_curves.cpp test_sweep_node.cpp test_sweep_controls.cpp
                      test_textures.cpp test_container_surfaces.cpp test_progress.cpp
              LIBS slv_scene slv_slf
              LABELS unit)
# docs/architecture.md's code examples are the tree's code, line for line.
add_test(NAME architecture_doc_code COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture_doc_code.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_doc_code PROPERTIES LABELS unit)
