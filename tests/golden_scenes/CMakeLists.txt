# Scene-level golden images: scenes/*.slf rendered headless by the slideview binary
# (OSMesa, no X: Tk stand-ins) and compared with images/*.png through slv_golden.
# SLV_UPDATE_GOLDEN=1 ctest -R test_golden_scenes rewrites them (look at each one).
if(TARGET slideview AND TARGET slv_golden)
  slv_add_gtest(NAME test_golden_scenes SOURCES test_golden_scenes.cpp LIBS slv_golden LABELS golden)
  target_compile_definitions(test_golden_scenes PRIVATE
    SLV_SLIDEVIEW="$<TARGET_FILE:slideview>"
    SLV_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    SLV_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/images"
    SLV_GOLDEN_OUT="${CMAKE_CURRENT_BINARY_DIR}/golden-out")
  add_dependencies(test_golden_scenes slideview)
  # Issue 18: the colours of a subdivision at every level, by hue (not a golden image).
  slv_add_gtest(NAME test_surface_levels SOURCES test_surface_levels.cpp LIBS slv_golden LABELS golden)
  target_compile_definitions(test_surface_levels PRIVATE
    SLV_SLIDEVIEW="$<TARGET_FILE:slideview>"
    SLV_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    SLV_GOLDEN_OUT="${CMAKE_CURRENT_BINARY_DIR}/golden-out")
  add_dependencies(test_surface_levels slideview)
endif()
