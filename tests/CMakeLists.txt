# Each folder under tests/ (and under tests/unit/) brings its own CMakeLists.txt.
slv_add_subdirectories(${CMAKE_CURRENT_SOURCE_DIR})
