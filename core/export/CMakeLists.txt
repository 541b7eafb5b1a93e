# slv_export: whole-scene exports of what a frame shows (scene/draw_list.h): POV-Ray,
# glTF binary, OBJ with its MTL, binary STL, RenderMan RIB (which walks the scene graph); one file pair per format over the view
# picked and placed by export_view. Sits above the scene (it reads a flattened Frame)
# and below app/ and tcl/, which call export_scene.
add_library(slv_export STATIC export_view.cpp pov.cpp gltf.cpp obj_scene.cpp stl_scene.cpp scene_export.cpp rib.cpp)
target_include_directories(slv_export PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_export PUBLIC slv_scene glm::glm)
