// Whole-scene export: what the current frame shows (its first window's first view,
// export_view.h) written to a file whose extension picks the format:
//   .pov  POV-Ray 3.7 scene (pov.h)
//   .glb  glTF 2.0 binary (gltf.h)
//   .obj  Wavefront OBJ in world coordinates, with FILE.mtl beside it (obj_scene.h)
//   .stl  binary STL in world coordinates (stl_scene.h)
//   .rib  RenderMan RIB of the scene graph (rib.h; needs SceneExportOptions::scene)
// The command line's --export-scene and Tcl's `slide export-scene` both come here.
#pragma once

#include <string>

#include "scene/draw_list.h"

namespace slv::scene {
class Scene;
}

namespace slv::exporter {

enum class SceneFormat { Unknown, Pov, Glb, Obj, Stl, Rib };
SceneFormat scene_format_from_path(const std::string& path);  // by extension, any case
// "expected .pov, .glb, .obj, .stl or .rib", for messages.
const char* scene_formats_expected();

struct SceneExportOptions {
  int width = 0, height = 0;  // the picture's pixels; 0: the window statement's size
  std::string title;          // said in the files that have comments (the scene's name)
  const scene::Scene* scene = nullptr;  // the frame's scene: RIB keeps its hierarchy
};

// Writes `path` (and for .obj its .mtl). false with a one-line *error naming the file
// and what went wrong. *note (if given) is set when something was left out that the
// user may not expect (the other views of a window with several).
bool export_scene(const scene::Frame& frame, const std::string& path, const SceneExportOptions& options,
                  std::string* error, std::string* note = nullptr);

}  // namespace slv::exporter
