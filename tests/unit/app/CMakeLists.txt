# The viewer's pure helpers (no GLFW, no Tk): the window layout arithmetic.
slv_add_gtest(NAME test_window_layout
              SOURCES test_window_layout.cpp ${PROJECT_SOURCE_DIR}/app/main/window_layout.cpp
              LABELS unit)
target_include_directories(test_window_layout PRIVATE ${PROJECT_SOURCE_DIR}/app)
