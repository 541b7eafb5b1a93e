// The whole view as one Wavefront OBJ with its MTL: every item's vertices moved to
// world space by its matrix (normals by the inverse transpose), one `o` per item,
// `usemtl` per surface, faces 1-based, reversed where the matrix mirrors so they
// stay counter-clockwise seen from outside. FLAT items have no `vn` (readers then
// shade facets flat). The MTL has per surface: Ka = ka * color, Kd = kd * color,
// Ks = ks (tinted by the colour as far as the surface is metallic), Ns = exponent,
// d 1 (surfaces are opaque). Curves are `l` segments, each in a material curve_N of
// its colour (illum 0: unlit, as the viewer draws them).
#pragma once

#include <string>

#include "export/export_view.h"

namespace slv::exporter {

struct ObjText {
  std::string obj, mtl;
};

// `mtl_name`: the MTL's file name as the OBJ's mtllib names it (beside the OBJ).
ObjText write_obj_scene(const ExportView& view, const std::string& mtl_name);

}  // namespace slv::exporter
