// Building a quad-edge mesh from a polygon soup (vertex-index loops), with repair.
//
// build_mesh runs in O(n) expected time: half-edges are grouped by their lower vertex
// with a counting sort (no hashing), orientation is made consistent by a breadth-first
// search over the facet adjacency, fans around every vertex are found with a
// union-find, and the quad-edge arrays are then written in one pass.
//
// Repairs, each listed in the BuildReport with the soup facet indices involved:
//  - degenerate facets (fewer than 3 vertices, a repeated vertex, an index out of
//    range) are dropped;
//  - facets whose orientation disagrees with their neighbours are flipped (per
//    connected patch, the orientation that flips fewer facets wins; ties keep the
//    lowest-numbered facet as it is). Where no consistent orientation exists (a
//    Moebius strip) the offending edges are cut open and reported;
//  - an edge shared by 3+ facets keeps the first two facets of opposite direction
//    as its sides; the other facets are cut loose along it (each gets a boundary edge
//    of its own there, so the mesh may hold two edge records between the same two
//    vertices). Where that leaves a vertex with separate fans it is split (below);
//  - a bow-tie vertex (several fans of facets meeting at one point) is split into
//    one vertex per fan; the copies are listed in vertex_source.
// Boundary loops become hole faces.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/mesh.h"

namespace slv::qe {

struct EdgeTag {
  uint32_t v0 = 0, v1 = 0;  // soup vertex indices (either order)
  float sharpness = 0.0f;   // 0 = smooth, >= 10 infinitely sharp
};

struct PolygonSoup {
  std::vector<glm::dvec3> positions;
  std::vector<uint32_t> facet_start;     // F+1 offsets into facet_vertices
  std::vector<uint32_t> facet_vertices;
  std::vector<int32_t> facet_surface;    // optional, per facet (-1 = inherit)
  // Optional attributes, carried into the mesh (empty = not given).
  std::vector<glm::dvec3> normals;       // per vertex
  std::vector<glm::dvec3> texcoords;     // per vertex
  // With texcoords: (index into facet_vertices, value) of the corners whose texture
  // coordinate is not their vertex's (the seams of a closed (u, v) domain); they
  // become Mesh::corner_texcoord. Any order.
  std::vector<std::pair<uint32_t, glm::dvec3>> corner_texcoords;
  std::vector<uint8_t> vertex_corner;    // per vertex (1 = SLF_VERTEX_CORNER)
  std::vector<float> vertex_sharpness;   // per vertex
  std::vector<EdgeTag> edge_tags;        // sharp edges

  size_t facet_count() const { return facet_start.empty() ? 0 : facet_start.size() - 1; }
  void add_facet(std::initializer_list<uint32_t> vs);
  void add_facet(const uint32_t* vs, size_t n);
  void clear();
};

struct BuildOptions {
  bool repair_orientation = true;  // false: keep facets as given, cut conflicting edges
};

struct NonManifoldEdge {
  uint32_t v0 = 0, v1 = 0;          // soup vertex indices
  std::vector<uint32_t> facets;     // every soup facet on the edge
  std::vector<uint32_t> detached;   // those that were cut off it
};

struct BuildReport {
  size_t vertices = 0, edges = 0, facets = 0, holes = 0;
  size_t boundary_edges = 0;
  std::vector<uint32_t> degenerate_facets;     // dropped (soup facet indices)
  std::vector<uint32_t> invalid_facets;        // dropped: index out of range / bad offsets
  std::vector<uint32_t> flipped_facets;        // reversed to agree with their neighbours
  std::vector<uint32_t> orientation_conflicts; // facets on edges cut because no consistent
                                               // orientation exists (non-orientable)
  std::vector<NonManifoldEdge> nonmanifold_edges;
  std::vector<uint32_t> boundary_facets;       // soup facets with at least one boundary edge
  std::vector<EdgeTag> unknown_edge_tags;      // tags naming no edge of the mesh
  // Mesh vertex i < soup.positions.size() is soup vertex i; the copies made by
  // splitting bow-ties follow, vertex_source[i - soup.positions.size()] naming the
  // soup vertex each copies (needed to update positions without rebuilding).
  std::vector<uint32_t> vertex_source;
  std::vector<uint32_t> face_facet;            // mesh face -> soup facet (kNone for holes)
  bool ok() const;  // nothing dropped, flipped, cut or split
  // e.g. "4 boundary edges (facets 3, 7); 1 facet flipped (facet 2)". Lists are capped.
  std::string summary() const;
};

// Replaces `out` with the mesh of `soup`. Never fails: what cannot be represented is
// dropped or cut and reported.
BuildReport build_mesh(const PolygonSoup& soup, Mesh& out, const BuildOptions& options = {});

// Mesh -> soup: every facet's Lnext loop (starting at face_edge), all vertices and
// their attributes, edge sharpness as tags (non-zero only). Holes are not facets.
PolygonSoup mesh_to_soup(const Mesh& mesh);

// Copies soup positions into a mesh built from it (same topology): the cheap update.
void update_positions(const PolygonSoup& soup, const BuildReport& report, Mesh& mesh);

}  // namespace slv::qe
