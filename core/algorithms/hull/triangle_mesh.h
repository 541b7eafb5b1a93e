// Writes a triangle set with known adjacency (from Quickhull, or the lower hull of
// lifted points) into a qe::Mesh with the Guibas-Stolfi operators: one make_edge per
// undirected edge, then every vertex's Onext ring assembled by successive splices in
// counter-clockwise order. Linear time, no hashing or sorting (the adjacency is given).
// Edges with no triangle on one side become boundary edges; their loops become holes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "quadedge/mesh.h"

namespace slv::algo {

struct TriangleAdjacency {
  // Counter-clockwise triangles (seen from outside / from +z) over mesh vertex ids;
  // nbr[t][i] is the triangle across v[t][i] -> v[t][(i+1)%3], or qe::kNone.
  std::vector<std::array<uint32_t, 3>> v;
  std::vector<std::array<uint32_t, 3>> nbr;
};

// `out` must already hold the vertices and no edges; faces are rebuilt. Returns the
// number of facets (triangles) made.
size_t triangles_to_mesh(const TriangleAdjacency& tris, qe::Mesh& out);

}  // namespace slv::algo
