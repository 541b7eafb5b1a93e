// The scene as one view of the current frame shows it, as a RenderMan RIB file
// (RenderMan Interface Specification 3.2, the text binding), for renderers such as
// Pixar's prman, 3Delight or Aqsis:
//   - the camera: the view's projection (perspective at "fov" 90, so that
//     ScreenWindow is the frustum at distance 1 exactly, or orthographic), clipping
//     planes, and the world-to-camera transform (RenderMan's camera is left-handed,
//     looking down +z: `Scale 1 1 -1` before the view matrix);
//   - the lights: ambientlight, distantlight, pointlight and spotlight of the standard
//     shaders, in world space (SLIDE's deaddistance/falloff are not the standard
//     pointlight's inverse square: they are written as a comment beside it);
//   - the instance hierarchy as nested AttributeBegin/End blocks, each node's
//     `ribbegin`/`ribend` text inserted verbatim around its contents, instance
//     transforms as ConcatTransform, surfaces as the standard `plastic` shader
//     (Color from color, Ka/Kd/Ks from reflectivity, roughness 1/exponent);
//   - geometry: polygonal nodes as PointsPolygons of their triangles with vertex
//     normals (and st where they have texture coordinates); Catmull-Clark and Loop
//     subdivision nodes as SubdivisionMesh of their control mesh, with `crease`,
//     `corner` and `interpolateboundary` tags from the semi-sharp creases (the
//     renderer subdivides to the limit); other schemes as their refined mesh;
//     curves as linear Curves.
// Reads the nodes' outputs as the last refresh left them (call after a frame). Unlike the
// other formats (scene_export.h) it walks the scene graph, not the flattened frame: the
// hierarchy and the control meshes are what a RenderMan renderer wants.
#pragma once

#include <ostream>
#include <string>

#include "scene/draw_list.h"

namespace slv::scene {
class Scene;
}

namespace slv::exporter {

struct RibOptions {
  std::string display = "slideview.tif";  // Display name ("file" driver, rgba)
  int width = 0, height = 0;              // Format; 0 = the window's size hint
  size_t window = 0, view = 0;            // which view of the frame
};

// Writes the RIB; false (and why) if the frame has no such view.
bool write_rib(const scene::Scene& scene, const scene::Frame& frame, const RibOptions& options, std::ostream& out,
               std::string* error);

}  // namespace slv::exporter
