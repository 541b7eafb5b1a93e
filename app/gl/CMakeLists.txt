# glad: the OpenGL 3.3 core loader, generated once with Debian's generator
# (`glad --reproducible --api gl:core=3.3 --out-path app/gl c`). Functions are loaded
# at run time through the context's get-proc-address (OSMesa, EGL or GLFW), so nothing
# here links libGL: that is what lets one binary render both headless and in a window.
add_library(slv_gl STATIC src/gl.c)
target_include_directories(slv_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slv_gl PUBLIC ${CMAKE_DL_LIBS})
