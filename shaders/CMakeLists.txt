# GLSL 330 core sources embedded into the binary at build time: every *.glsl here
# becomes a string constant in a generated .cpp, looked up by file name through
# slv::shaders::source("surface.vert.glsl"). The shaders then cannot go missing at
# run time, and editing one rebuilds only this small library.
file(GLOB SLV_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
list(SORT SLV_SHADER_FILES)
set(SLV_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${SLV_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SLV_SHADERS_CPP} "-DFILES=${SLV_SHADER_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SLV_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)
add_library(slv_shaders STATIC ${SLV_SHADERS_CPP} shader_table.cpp)
target_include_directories(slv_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
