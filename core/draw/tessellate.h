// From a qe::Mesh to what the renderer draws (MeshBuffers): the per-frame path.
//
// Facets are fan-triangulated from their face_edge corner (facets are usually convex;
// a fan of a non-convex facet may overlap itself). Positions are floats, normals are
// per vertex: the mesh's own normals when it has them, else angle-weighted facet
// normals (Thuermer and Wuethrich 1998). Triangles are grouped in batches by
// face_surface when any facet has a surface of its own. edges holds every live edge
// once (for WIRE and LOD EDGES).
//
// Sharp edges (edge_sharpness > 0, not on a boundary) are shaded sharp: at a vertex
// with two or more of them the facets around it fall into sectors between the sharp
// edges, and every sector after the first gets its own copy of the vertex (appended
// after the mesh's vertices: positions[nv + k] is vertex dup_source k's) with the
// angle-weighted normal of that sector alone, or the mesh's own normal for that sector
// when it gives one (qe::Mesh::sector_normal: a subdivision result's one-sided limit
// normals at interior crease and corner vertices). A crease then shows as a crease in
// smooth shading instead of being averaged away. A vertex with one sharp edge (a dart)
// is not split: the surface is smooth around the end of a crease. Given normals (a
// subdivision result's limit normals) are kept everywhere else.
//
// Texture coordinates (when the mesh has them) are per vertex, except at the corners
// qe::Mesh::corner_texcoord lists (the seams of a closed (u, v) domain): each distinct
// (vertex, value) there gets a copy of the vertex, appended after the split copies,
// that only the triangles use. Normals are computed without the seam copies and then
// copied to them, so a texture seam never shows in the shading.
//
// A Tessellator remembers the facet loops in flat arrays, so when only positions
// change (a dynamic vertex coordinate, a subdivision sweep) update_positions rewrites
// positions, normals and the bounding box in one linear pass (the normal sums split
// between two threads on large meshes), keeps the index buffers and bumps only
// geometry_version: the renderer then re-uploads vertices only.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/mesh.h"
#include "draw/draw_buffers.h"

namespace slv::draw {

class Tessellator {
 public:
  // Topology changed: rebuild everything; bumps topology_version and geometry_version.
  // Gives `out` a fresh id when it has none.
  void build(const qe::Mesh& mesh, MeshBuffers& out);
  // Positions changed, topology did not (same vertex and facet structure as the last
  // build). Returns false, doing nothing, if the vertex count no longer matches.
  bool update_positions(const qe::Mesh& mesh, MeshBuffers& out);

 private:
  // Facets from which compute_geometry splits the normal sums between two threads.
  static constexpr size_t kParallelFacets = 50000;
  void compute_geometry(const qe::Mesh& mesh, MeshBuffers& out);
  void compute_vertices(const qe::Mesh& mesh, MeshBuffers& out);
  // The output vertex drawing corner e of its facet (seams: a copy; else `output`).
  uint32_t seam_vertex(const qe::Mesh& mesh, qe::QEdge e, uint32_t output);
  void accumulate_normals(const std::vector<glm::vec3>& pos, size_t f0, size_t f1,
                          std::vector<glm::vec3>& sum) const;
  void accumulate_facets(const std::vector<glm::vec3>& pos, const uint32_t* facets, size_t n,
                         std::vector<glm::vec3>& sum) const;
  std::vector<std::pair<qe::QEdge, uint32_t>> split_sharp_vertices(const qe::Mesh& mesh, std::vector<uint8_t>& is_split);
  std::vector<uint32_t> loop_start_;   // per facet, into loop_vertex_
  std::vector<uint32_t> loop_vertex_;  // facet corners in order: output vertex (a copy for
                                       // a corner in a later sector of a split vertex)
  size_t vertices_ = 0;
  // Split vertices (see above): the copies' mesh vertices, every split vertex and its
  // copies (output indices), and the facets (in loop order) around split vertices.
  // vertices_ + dup_source_.size() output vertices in all.
  std::vector<uint32_t> dup_source_;
  std::vector<uint32_t> split_outputs_;
  std::vector<qe::QEdge> split_starts_;  // per split_outputs_ entry: the sharp edge its sector begins with
  std::vector<uint32_t> split_missing_;  // scratch: split outputs the mesh gives no sector normal
  std::vector<uint32_t> split_facets_;
  std::vector<glm::vec3> split_sum_;   // scratch for their sector normals
  std::vector<glm::vec3> second_sum_;  // the second thread's normal sums (kept between frames)
  // Texture seam copies (output index vertices_ + dup_source_.size() + k): the output
  // vertex each copies, and its texture coordinate.
  std::vector<uint32_t> seam_source_;
  std::vector<glm::vec2> seam_uv_;
  std::map<std::tuple<uint32_t, float, float>, uint32_t> seam_copies_;  // (output, u, v) -> copy
};

// One-shot convenience: Tessellator().build(mesh, out).
void tessellate(const qe::Mesh& mesh, MeshBuffers& out);

// Segment pairs (2 points each) for overlays: the boundary edges (an edge with a hole
// on one side), and every live edge (control-mesh wireframes).
std::vector<glm::vec3> boundary_segments(const qe::Mesh& mesh);
std::vector<glm::vec3> edge_segments(const qe::Mesh& mesh);

}  // namespace slv::draw
