// One level of refined topology in compact arrays (the role of OpenSubdiv's
// Vtr::Level): faces as vertex loops, edges with their one or two faces, sharpness,
// and vertex incidence lists. The refiners (refine_*.cpp) build level L+1 from level L
// directly from the split pattern, without hashing; only the control level and the
// dual/sqrt3 levels pair half-edges by sorting (build_edges).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quadedge/big_arrays.h"

namespace slv::algo::subdiv {

// Large arrays on transparent huge pages (quadedge/big_arrays.h): a million-face level
// touches a few hundred MB of fresh memory, and with 4 KB pages the page faults cost
// more than the refinement itself on a virtual machine. big_resize does not clear what
// it keeps: when a rebuild of the same node finds an array at its size already, nothing
// is reset (kept entries are stale, so the callers overwrite every one; clearing a big
// mesh's arrays first would cost about as much as writing them).
using qe::big_resize;
template <class T>
void big_assign(std::vector<T>& v, size_t n, const T& x) {
  qe::assign_big(v, n, x);
}

inline constexpr uint32_t kNoIndex = 0xffffffffu;
inline constexpr float kInfiniteSharpness = 10.0f;  // OpenSubdiv's SHARPNESS_INFINITE

inline bool is_infinite(float s) { return s >= kInfiniteSharpness; }
// OpenSubdiv's uniform decay: infinite stays, semi-sharp loses one per level.
inline float decay(float s) { return is_infinite(s) ? s : (s > 1.0f ? s - 1.0f : 0.0f); }

struct Level {
  uint32_t vertex_count = 0;
  std::vector<uint32_t> face_begin{0};  // F+1 offsets into face_verts / face_edges
  std::vector<uint32_t> face_verts;     // counter-clockwise loops
  std::vector<uint32_t> face_edges;     // corner i: the edge (face_verts[i], face_verts[i+1])
  std::vector<uint32_t> edge_verts;     // 2 per edge
  std::vector<uint32_t> edge_faces;     // 2 per edge; the second is kNoIndex on a boundary
  std::vector<float> edge_sharpness;    // boundary edges are infinite
  std::vector<float> vertex_sharpness;  // SLF_VERTEX_CORNER is infinite
  std::vector<uint8_t> face_hole;       // faces dropped from the output (BoundaryInterpolation::None); empty = none
  std::vector<uint8_t> vertex_corner;   // carried to the output mesh
  // The control facet (its face index in the control qe::Mesh) each face descends
  // from, by the rule of face_origin.h; empty = not tracked (no control facet has a
  // surface of its own, the common case, which then costs nothing).
  std::vector<uint32_t> face_origin;
  // The size of every face when they all have the same (then face f starts at
  // face_begin[f] = size * f); 0 = mixed or not known. The primal splits set it, and
  // control_level.
  uint32_t uniform_face_size = 0;
  // Set by the primal splits (and only there), which number every child edge and face
  // by place, so that the direction of each corner's edge is fixed: QuadSplit: face f
  // is corners 4f .. 4f+3, and corner i's edge leaves the corner's vertex for i = 0, 1
  // and enters it for i = 2, 3. TriangleSplit: face f is corners 3f .. 3f+2; in the
  // three corner faces of a parent face (f % 4 < 3) corner 2's edge enters its vertex
  // and the others leave it, in the middle face (f % 4 = 3) all three enter. The half
  // of a corner's edge at either end (half_leaving, half_entering in primal_scheme.h)
  // is then known without reading that edge's vertices: a scattered read per corner
  // spared in the next split and in the mesh writer.
  enum class CornerLayout : uint8_t { Unknown, QuadSplit, TriangleSplit };
  CornerLayout corner_layout = CornerLayout::Unknown;

  // Vertex incidence (build_incidence): edges and faces around each vertex, unordered.
  std::vector<uint32_t> vedge_begin, vedges;
  std::vector<uint32_t> vface_begin, vfaces;
  // The offsets above are all there, but of the lists only each vertex's first edge
  // (split_primal without lists; complete_incidence fills them in).
  bool partial_incidence = false;
  // A control level: the half-edges build_edges could not pair manifoldly (control_level
  // reports it again when it keeps the pairing).
  size_t unpaired_edges = 0;

  uint32_t face_count() const { return static_cast<uint32_t>(face_begin.size() - 1); }
  uint32_t edge_count() const { return static_cast<uint32_t>(edge_verts.size() / 2); }
  uint32_t face_size(uint32_t f) const { return face_begin[f + 1] - face_begin[f]; }
  bool is_boundary_edge(uint32_t e) const { return edge_faces[2 * e + 1] == kNoIndex; }
  uint32_t other_vertex(uint32_t e, uint32_t v) const {
    return edge_verts[2 * e] == v ? edge_verts[2 * e + 1] : edge_verts[2 * e];
  }
  uint32_t valence(uint32_t v) const { return vedge_begin[v + 1] - vedge_begin[v]; }
  uint32_t vface_count(uint32_t v) const { return vface_begin[v + 1] - vface_begin[v]; }
  bool has_holes() const {
    for (uint8_t h : face_hole)
      if (h) return true;
    return false;
  }
  // Corner index (into face_verts) of edge e in face f, or kNoIndex; the first one after
  // corner `after` if given (an edge with f on both sides has two). Inline: the splits
  // and the rules call it per edge.
  uint32_t corner_of_edge(uint32_t f, uint32_t e, uint32_t after = kNoIndex) const {
    for (uint32_t c = after == kNoIndex ? face_begin[f] : after + 1; c < face_begin[f + 1]; ++c)
      if (face_edges[c] == e) return c;
    return kNoIndex;
  }
  // The edge between u and w, or kNoIndex (needs incidence).
  uint32_t find_edge(uint32_t u, uint32_t w) const;
  size_t memory_bytes() const;
};

// Fills vedge*/vface* from edge_verts and face_verts (counting sort, O(n)).
void build_incidence(Level& level);

// The level's boundary as corners: bout[v] is the corner whose face edge leaves v along
// the boundary, bin[v] the one whose edge enters it (kNoIndex off the boundary; both
// empty when the level has no boundary). False if a vertex has two boundary fans (a
// bow-tie), which the direct mesh writers leave to the builder.
bool boundary_corners(const Level& level, std::vector<uint32_t>& bout, std::vector<uint32_t>& bin);

// Pairs the half-edges of face_verts into edges (sorting), filling face_edges,
// edge_verts and edge_faces; sharpness arrays are reset to 0. Returns the number of
// half-edges that could not be paired manifoldly (a third face on an edge, or two
// faces using it in the same direction); those get edges of their own.
size_t build_edges(Level& level);

}  // namespace slv::algo::subdiv
