// POV-Ray 3.7 scene text of an exported view (export_view.h): the camera framing the
// same picture, the lights, one mesh2 per item (its own vertices with the item's
// matrix), the background. Render with the size it was exported for, e.g.
//   povray +W800 +H600 File_Gamma=1 scene.pov
// (the file's first lines say which).
//
// Mapping, and where POV-Ray differs from the viewer:
//   camera       perspective: location, direction to the window's centre, right and up
//                spanning the fitted window (an off-centre frustum stays off-centre);
//                parallel: orthographic with the same window. No near/far clipping.
//   ambient      the ambient lights' colours summed into global_settings ambient_light;
//                a surface's ka is its finish's ambient.
//   directional  a parallel light_source far out against its direction.
//   point, spot  light_source at the position (spot: spotlight, falloff = angle,
//                tightness = angularfalloff); falloff > 0 as fade_distance =
//                deaddistance, fade_power = falloff: POV-Ray's 2/(1+(d/dd)^p) where
//                the viewer has min(1, (dd/d)^p), alike near the dead distance.
//   surface      pigment rgb color; finish ambient ka, diffuse kd, specular ks,
//                roughness 1/exponent (POV-Ray's highlight is the same Blinn lobe),
//                metallic; colours are linear (assumed_gamma 1) and the viewer writes
//                them without gamma: File_Gamma=1 gives its colours.
//   shading      GOURAUD/PHONG items carry their vertex normals (smooth), FLAT ones
//                none (each triangle its plane).
// POV-Ray casts shadows, which the viewer does not draw. Curves are not written: their
// lines are a pixel width, which no POV-Ray object has.
#pragma once

#include <string>

#include "export/export_view.h"

namespace slv::exporter {

// `title`: said in the header comment (the scene's file name).
std::string write_pov(const ExportView& view, const std::string& title);

}  // namespace slv::exporter
