// The quad-edge kernel (Guibas and Stolfi, "Primitives for the manipulation of
// general subdivisions and the computation of Voronoi diagrams", ACM TOG 4(2), 1985).
//
// Index-based: an edge record holds four quarter-edges, and a quarter-edge is named by
// the integer 4*edge + r (r = 0..3). r = 0 and 2 are the primal halves (they carry a
// vertex: their origin); r = 1 and 3 are the dual halves (they carry a face: the face
// they start in, i.e. the Right face of the primal edge they rotate from). So
//   Rot(e) = (e & ~3) | ((e + 1) & 3),  Sym(e) = e ^ 2,  InvRot(e) = (e & ~3) | ((e + 3) & 3)
// and the only stored topology is Onext (one array) plus one origin per quarter-edge.
// The dual mesh (dual node, Voronoi of a Delaunay triangulation) is a change of view.
//
// Surfaces with boundary: every boundary loop is a face flagged as a hole (not drawn,
// not a facet), so every edge always has two faces and the algebra stays closed.
// Attributes live in separate arrays beside the topology (structure of arrays).
//
// This header is the contract every mesh node builds on: keep it stable; add, don't change.
//
// Debug builds (no NDEBUG) assert the preconditions of the accessors and operators
// below: quarter-edges in range and on live records, elements in range, operator
// arguments of the kinds the operator needs. Release builds compile them out.
#pragma once

#include <cassert>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

namespace slv::qe {

using QEdge = uint32_t;  // a quarter-edge: 4 * edge + r
using Index = uint32_t;  // a vertex, face or edge index
inline constexpr uint32_t kNone = 0xffffffffu;

inline constexpr QEdge rot(QEdge e) { return (e & ~3u) | ((e + 1u) & 3u); }
inline constexpr QEdge sym(QEdge e) { return e ^ 2u; }
inline constexpr QEdge invrot(QEdge e) { return (e & ~3u) | ((e + 3u) & 3u); }
inline constexpr Index edge_of(QEdge e) { return e >> 2; }
inline constexpr bool is_primal(QEdge e) { return (e & 1u) == 0; }
inline constexpr QEdge primal(Index edge) { return edge << 2; }

class Mesh {
 public:
  // ---- traversal (all O(1)) --------------------------------------------------------
  QEdge onext(QEdge e) const {
    assert(live_quarter(e) && "onext of a quarter-edge out of range or on a freed record");
    return onext_[e];
  }
  QEdge oprev(QEdge e) const { return rot(onext(rot(e))); }
  QEdge lnext(QEdge e) const { return rot(onext(invrot(e))); }
  QEdge lprev(QEdge e) const { return sym(onext(e)); }
  QEdge rnext(QEdge e) const { return invrot(onext(rot(e))); }
  QEdge rprev(QEdge e) const { return onext(sym(e)); }
  QEdge dnext(QEdge e) const { return sym(onext(sym(e))); }
  QEdge dprev(QEdge e) const { return invrot(onext(invrot(e))); }

  // Origin vertex of a primal quarter-edge; for a dual one, its origin face.
  // (e, Sym, Rot and InvRot share one record, so one liveness check covers all four.)
  Index org(QEdge e) const {
    assert(live_quarter(e) && "org of a quarter-edge out of range or on a freed record");
    return org_[e];
  }
  Index dest(QEdge e) const {
    assert(live_quarter(e) && "dest of a quarter-edge out of range or on a freed record");
    return org_[sym(e)];
  }
  Index left(QEdge e) const {  // face on the left
    assert(live_quarter(e) && "left of a quarter-edge out of range or on a freed record");
    return org_[invrot(e)];
  }
  Index right(QEdge e) const {  // face on the right
    assert(live_quarter(e) && "right of a quarter-edge out of range or on a freed record");
    return org_[rot(e)];
  }
  void set_org(QEdge e, Index v);                          // also updates vertex_edge
  void set_dest(QEdge e, Index v) { set_org(sym(e), v); }
  void set_left(QEdge e, Index f);                         // also updates face_edge
  void set_right(QEdge e, Index f) { set_left(sym(e), f); }

  // ---- the Guibas-Stolfi operators ---------------------------------------------------
  QEdge make_edge();                 // a new isolated edge; reuses deleted records
  void splice(QEdge a, QEdge b);     // its own inverse
  QEdge connect(QEdge a, QEdge b);   // new edge from dest(a) to org(b), left faces as a
  void delete_edge(QEdge e);         // detaches and frees the record
  void swap(QEdge e);                // flips the diagonal of the two triangles at e

  // ---- elements ------------------------------------------------------------------------
  Index add_vertex(const glm::dvec3& p);
  Index add_face(bool hole = false);
  void reserve(size_t vertices, size_t edges, size_t faces);
  void clear();

  size_t vertex_count() const { return position.size(); }
  size_t face_count() const { return face_hole.size(); }    // facets and holes
  size_t facet_count() const;                                // faces that are not holes
  size_t edge_count() const;                                 // live edges
  size_t edge_capacity() const { return onext_.size() / 4; } // including freed records
  bool edge_alive(Index edge) const {
    assert(4 * size_t(edge) < onext_.size() && "edge_alive of an edge record out of range");
    return onext_[4 * size_t(edge)] != kNone;
  }

  QEdge vertex_edge(Index v) const {  // an edge leaving v, or kNone
    assert(v < vertex_edge_.size() && "vertex_edge of a vertex out of range");
    return vertex_edge_[v];
  }
  QEdge face_edge(Index f) const {  // an edge with left(e) == f
    assert(f < face_edge_.size() && "face_edge of a face out of range");
    return face_edge_[f];
  }
  bool is_hole(Index f) const {
    assert(f < face_hole.size() && "is_hole of a face out of range (or kNone: an unlabelled face)");
    return face_hole[f] != 0;
  }
  bool is_boundary_edge(Index edge) const;  // one of its two faces is a hole
  // Sharp (edge_sharpness > 0) and not on a boundary: the edges that split the facets
  // around their ends into sectors (sector_normal, the renderer's crease split).
  bool is_crease_edge(Index edge) const {
    return edge < edge_sharpness.size() && edge_sharpness[edge] > 0.0f && !is_boundary_edge(edge);
  }
  // The normal sector_normal gives the sector that begins at quarter-edge e, or null.
  const glm::dvec3* sector_normal_at(QEdge e) const;
  // The texture coordinate of the corner of quarter-edge e (out of its vertex, the
  // corner's facet on its left): corner_texcoord's entry for e, else the vertex's.
  glm::dvec3 texcoord_at(QEdge e) const;

  // ---- additions (owner: kernel) -----------------------------------------------------
  // Drops freed edge records and renumbers the live ones densely (order kept), so
  // edge_capacity() == edge_count(); per-edge attributes move with their edges.
  void compact_edges();
  // Vertices with no edge (vertex_edge == kNone) are legal: an unused `vertex` of a
  // mesh node, or one that a builder dropped with its degenerate facets.

  // Assigns a fresh face to every Lnext orbit of primal edges (after an algorithm such
  // as Delaunay or Quickhull has built the edges only). Orbits for which is_hole_orbit
  // returns true become holes (e.g. the outer face of a triangulation).
  template <class IsHoleOrbit>
  void rebuild_faces(IsHoleOrbit&& is_hole_orbit);

  // ---- attributes (structure of arrays; indexed by vertex, edge or face) -------------
  std::vector<glm::dvec3> position;        // per vertex
  std::vector<glm::dvec3> normal;          // per vertex; empty when not given
  // With `normal`, optionally: one-sided normals at vertices where two or more sharp
  // (non-boundary) edges meet, which the renderer splits into one copy per sector
  // (nodes/container/tessellate.h). The sector beginning at sharp quarter-edge e (out
  // of the vertex; counter-clockwise from e to the next sharp edge) is shaded with the
  // normal paired with e. Sorted by quarter-edge; sectors without an entry get their
  // facets' averaged normal. Empty when not given.
  std::vector<std::pair<QEdge, glm::dvec3>> sector_normal;  // (sort_sector_normals)
  std::vector<glm::dvec3> texcoord;        // per vertex; empty when not given
  // With `texcoord`: the corners whose texture coordinate is not their vertex's, where
  // a closed surface's (u, v) domain has a seam (a sphere's u = 0 = 1 meridian, its
  // poles) and the vertex would need two values. Keyed by the quarter-edge out of the
  // vertex with the corner's facet on its left, sorted by it (sort_corner_texcoords).
  // The renderer gives such a corner its own copy of the vertex (draw/tessellate.h).
  std::vector<std::pair<QEdge, glm::dvec3>> corner_texcoord;
  std::vector<uint8_t> vertex_corner;      // per vertex: 1 = SLF_VERTEX_CORNER
  std::vector<float> vertex_sharpness;     // per vertex (0 = smooth, >= 10 infinite)
  std::vector<float> edge_sharpness;       // per edge record (0 = smooth, >= 10 infinite)
  std::vector<int32_t> face_surface;       // per face: a surface id of the scene, -1 = inherit
  std::vector<uint8_t> face_hole;          // per face: 1 = boundary loop, not a facet

 private:
  // Bulk builders (builder.cpp, dual.cpp) write onext/org directly and then restore
  // the invariants themselves; nothing else should.
  friend struct MeshAccess;
  // For the debug assertions: e names a quarter-edge of an allocated record that is not
  // freed (edge_alive's test, without its range assertion).
  bool live_quarter(QEdge e) const { return e < onext_.size() && onext_[e & ~3u] != kNone; }
  size_t live_edges_ = 0;
  std::vector<QEdge> onext_;       // per quarter-edge; kNone on a freed record
  std::vector<Index> org_;         // per quarter-edge: vertex (primal) or face (dual)
  std::vector<Index> free_edges_;  // deleted records for reuse
  std::vector<QEdge> vertex_edge_; // per vertex
  std::vector<QEdge> face_edge_;   // per face
};

// Puts sector normals in Mesh::sector_normal's order (by quarter-edge).
void sort_sector_normals(std::vector<std::pair<QEdge, glm::dvec3>>& sectors);
// Puts corner texture coordinates in Mesh::corner_texcoord's order (by quarter-edge;
// stable, so of a corner listed twice the first stays first).
void sort_corner_texcoords(std::vector<std::pair<QEdge, glm::dvec3>>& corners);

}  // namespace slv::qe

#include "quadedge/mesh_inl.h"  // rebuild_faces
