add_library(slv_util STATIC diagnostics.cpp frame_pattern.cpp progress.cpp)
target_include_directories(slv_util PUBLIC ${PROJECT_SOURCE_DIR}/core)
