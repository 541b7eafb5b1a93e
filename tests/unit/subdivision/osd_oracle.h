// OpenSubdiv as the oracle: uniform refinement of a polygon soup (with its sharpness
// tags and corners) to `level`, returning the last level's vertex positions.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/builder.h"

namespace slv::test {

enum class OsdScheme { Catmark, Loop };
enum class OsdBoundary { None, EdgeOnly, EdgeAndCorner };

std::vector<glm::dvec3> osd_refine(const qe::PolygonSoup& soup, OsdScheme scheme, int level,
                                   OsdBoundary boundary = OsdBoundary::EdgeOnly,
                                   size_t* face_count = nullptr);

// Limit normals by OpenSubdiv (PrimvarRefinerReal<double>::Limit with tangents: the
// normal is tan1 x tan2, normalised) at the last level's refined vertices, with each
// vertex's rule and boundary flag at that level.
struct OsdLimitNormals {
  enum Rule : uint8_t { Smooth, Dart, Crease, Corner };
  std::vector<glm::dvec3> position;  // refined (not limit) positions, to match vertices by
  std::vector<glm::dvec3> normal;
  std::vector<uint8_t> rule, boundary;
};
OsdLimitNormals osd_limit_normals(const qe::PolygonSoup& soup, OsdScheme scheme, int level,
                                  OsdBoundary boundary = OsdBoundary::EdgeOnly);

}  // namespace slv::test
