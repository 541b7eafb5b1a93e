// glTF 2.0 binary (.glb) of an exported view (export_view.h), written directly: a
// 12-byte header, a JSON chunk and a BIN chunk, each padded to 4 bytes.
//
//   nodes      node 0 "slideview" holds one node per item (its name, its matrix,
//              its mesh) and the camera's node; items drawing the same buffers with
//              the same surfaces and shading share one mesh
//   meshes     one primitive per surface of the item (triangles, uint32 indices)
//              over shared POSITION (with min/max), NORMAL (GOURAUD/PHONG items; a
//              FLAT one has none, and glTF readers then shade facets flat, as the
//              spec asks) and TEXCOORD_0 (v flipped: glTF's origin is the top left)
//   materials  pbrMetallicRoughness: baseColorFactor = color, metallicFactor =
//              metallic, roughnessFactor from the exponent ((2 / (exponent + 2))^1/4,
//              the GGX roughness whose lobe is about the Blinn one; 1 with no
//              specular); doubleSided for SLF_HOLLOW items; an SLF_TEXMAP bitmap on
//              an item with texture coordinates is embedded as a PNG image and is the
//              baseColorTexture (the factor then white: the texel replaces the colour,
//              as in the viewer); environment maps have no glTF form
//   curves     a node and mesh each: one LINES primitive over the segments' points,
//              in an unlit material of the curve's colour (KHR_materials_unlit)
//   camera     perspective: yfov and aspectRatio of the fitted window (glTF cannot
//              shift the centre of an off-centre frustum); parallel: orthographic
//              xmag/ymag; znear, zfar
//   lights     KHR_lights_punctual: directional, point and spot lights on nodes of
//              their own (a glTF light shines down its node's -z); ambient light has
//              no glTF form and is left out
#pragma once

#include <string>

#include "export/export_view.h"

namespace slv::exporter {

std::string write_glb(const ExportView& view);

}  // namespace slv::exporter
