# glad: the OpenGL 3.3 core loader, generated at build time by Debian's generator
# (python3-glad, found in cmake/slv_dependencies.cmake) into the build tree; nothing
# generated is committed. --reproducible uses the specification packaged with glad
# instead of downloading the latest, so the loader changes only with the package.
# Functions are loaded at run time through the context's get-proc-address (OSMesa,
# EGL or GLFW), so nothing here links libGL: that is what lets one binary render both
# headless and in a window.
set(SLV_GLAD_DIR ${CMAKE_BINARY_DIR}/generated/glad)
set(SLV_GLAD_HEADERS ${SLV_GLAD_DIR}/include/glad/gl.h
                     ${SLV_GLAD_DIR}/include/KHR/khrplatform.h)
set(SLV_GLAD_SOURCE ${SLV_GLAD_DIR}/src/gl.c)
add_custom_command(
  OUTPUT ${SLV_GLAD_HEADERS} ${SLV_GLAD_SOURCE}
  COMMAND ${SLV_GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3
          --out-path ${SLV_GLAD_DIR} c
  DEPENDS ${SLV_GLAD_EXECUTABLE}
  COMMENT "Generating the OpenGL 3.3 core loader with glad"
  VERBATIM)
# The headers are listed as sources so that every target linking slv_gl waits for them.
add_library(slv_gl STATIC ${SLV_GLAD_SOURCE} ${SLV_GLAD_HEADERS})
target_include_directories(slv_gl PUBLIC ${SLV_GLAD_DIR}/include)
target_link_libraries(slv_gl PUBLIC ${CMAKE_DL_LIBS})
