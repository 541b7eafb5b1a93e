slv_add_gtest(NAME test_scene
              SOURCES test_transform.cpp test_scene_build.cpp test_dirty.cpp test_mesh_family.cpp test_declarations.cpp test_curves.cpp
              LIBS slv_scene slv_slf
              LABELS unit)
