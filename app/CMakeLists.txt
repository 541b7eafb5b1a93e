# app/: everything that touches GL, windows or the process (render, context, gl,
# overlay, main, cli). Each subfolder with a CMakeLists.txt adds itself.
slv_add_subdirectories(${CMAKE_CURRENT_SOURCE_DIR})
