slv_add_gtest(NAME test_scene_export SOURCES test_scene_export.cpp test_frame_pattern.cpp LIBS slv_export LABELS unit)
