# slv_io: mesh import/export (OBJ with OpenSubdiv tags, PLY, OFF, STL) and images
# (texture bitmaps through Debian's stb_image, libstb-dev; PNG encoding for the glTF
# export through its stb_image_write).
add_library(slv_io STATIC mesh_io.cpp obj.cpp off.cpp ply.cpp stl.cpp image.cpp png_write.cpp)
target_include_directories(slv_io PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_io PUBLIC slv_quadedge PRIVATE PkgConfig::STB)
