// `slideview MODEL.obj|.ply|.off|.stl`: a mesh file is opened as a small generated
// scene, not parsed as SLIDE text. The mesh becomes the object `model`, the instance of
// the subdivision node `sModel`, whose fields read the array sModel that slideui's
// subdivision panel edits (scheme, levels, control mesh, shading, lod, solid), in the
// default window, camera and light (spec 11.4). OBJ crease and corner tags become the
// control mesh's sharp and semi-sharp edges and corners.
#pragma once

#include <string>

#include "quadedge/builder.h"
#include "scene/scene.h"
#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::app {

// By extension, case-insensitive.
bool is_mesh_file(const std::string& path);

// The scene text for `path`: the panel in tclinit and the subdivision node.
std::string mesh_scene_text(const std::string& path);

// mesh_scene_text parsed under the mesh file's name, with no lines or columns in its
// locations: a diagnostic about the generated nodes (an open mesh's boundary edges)
// then names the mesh file alone, not a line of a text nobody wrote. `read` false (the
// file was broken): an empty scene.
slf::SceneFile parse_mesh_scene(const std::string& path, bool read, SourceFiles& files, Diagnostics& diags);

// Reads `path`. A broken file adds one located error per problem (file:line:column,
// every bad line of an OBJ file) and returns false.
bool read_mesh_file(const std::string& path, qe::PolygonSoup& soup, SourceFiles& files, Diagnostics& diags);
// The soup read as the object `model` of `scene` (the scene text's instance).
void import_mesh(scene::Scene& scene, qe::PolygonSoup soup);

}  // namespace slv::app
