// A compact planar triangulation (triangle soup with adjacency) used while building the
// CDT: faster to flip in than the general quad-edge mesh, converted once at the end.
// Internal to slv_generalface.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geom/predicates.h"
#include "quadedge/mesh.h"

namespace slv::algo::gf {

inline constexpr uint32_t kNo = 0xffffffffu;

struct Tri2 {
  // Triangle t has vertices v[t] counter-clockwise; edge i runs v[t][i] -> v[t][(i+1)%3],
  // nb[t][i] is the triangle across it (kNo on the boundary), con[t][i] marks a
  // constrained (input) edge.
  std::vector<std::array<uint32_t, 3>> v;
  std::vector<std::array<uint32_t, 3>> nb;
  std::vector<std::array<uint8_t, 3>> con;

  void add(uint32_t a, uint32_t b, uint32_t c) { v.push_back({a, b, c}); }
  size_t size() const { return v.size(); }

  // Computes nb from v (vertices 0..nverts-1), in linear time.
  void build_adjacency(size_t nverts);
  // Marks each (a, b) as constrained; returns how many were not edges of the mesh.
  size_t mark_constraints(size_t nverts, const std::vector<std::array<uint32_t, 2>>& edges);
  // Lawson flips across unconstrained edges until every one is locally Delaunay.
  // Returns the number of flips; *converged is false if the cap was hit (naive float).
  size_t make_delaunay(const std::vector<glm::dvec2>& p, geom::Accuracy acc, bool* converged);
  // Flips the edge i of triangle t (which must have a neighbour): afterwards t and its
  // neighbour share the other diagonal of their quadrilateral.
  void flip(uint32_t t, int i);
};

// Converts to a quad-edge mesh: one vertex per point (positions pts3), one facet per
// triangle, boundary loops as hole faces. Vertices no triangle uses are still added.
void tri2_to_mesh(const Tri2& tri, const std::vector<glm::dvec2>& pts2,
                  const std::vector<glm::dvec3>& pts3, qe::Mesh& out);

}  // namespace slv::algo::gf
