// The whole view as one binary STL: every item's triangles in world space (its matrix
// applied, reversed where the matrix mirrors, so they stay counter-clockwise seen from
// outside), each with its facet normal, float32 as the format has it. STL keeps no
// surfaces, names, normals per vertex or lines (curves are left out).
#pragma once

#include <string>

#include "export/export_view.h"

namespace slv::exporter {

std::string write_stl_scene(const ExportView& view);

}  // namespace slv::exporter
