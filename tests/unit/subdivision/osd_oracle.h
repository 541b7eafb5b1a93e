// OpenSubdiv as the oracle: uniform refinement of a polygon soup (with its sharpness
// tags and corners) to `level`, returning the last level's vertex positions.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/builder.h"

namespace slv::test {

enum class OsdScheme { Catmark, Loop };
enum class OsdBoundary { None, EdgeOnly, EdgeAndCorner };

std::vector<glm::dvec3> osd_refine(const qe::PolygonSoup& soup, OsdScheme scheme, int level,
                                   OsdBoundary boundary = OsdBoundary::EdgeOnly,
                                   size_t* face_count = nullptr);

}  // namespace slv::test
