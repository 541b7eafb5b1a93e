// Limit normals of Catmull-Clark and Loop surfaces, for shading the refined mesh.
//
// At every vertex of a refined mesh, OpenSubdiv's limit tangent masks (Sdc
// catmarkScheme.h / loopScheme.h: assign{Smooth,Crease,Corner}LimitTangentMasks) give
// two tangents of the limit surface as weighted sums of the vertex's 1-ring; the
// normal is their cross product. That is the normal of the surface the refinement
// converges to, so shading does not show the facets of a coarse level (the averaged
// facet normals the tessellator computes otherwise do).
//
// The vertex rule is OpenSubdiv's at the last level (sharpness already decayed):
//   - interior Smooth or Dart vertex: the smooth masks;
//   - boundary vertex (one hole in its ring): the crease masks along the boundary,
//     or the corner masks when it is sharp (EDGE_AND_CORNER, SLF_VERTEX_CORNER) or has
//     a sharp interior edge besides the boundary, exactly as OpenSubdiv's Limit();
//   - interior Crease or Corner vertex: the limit normal is discontinuous there (each
//     side of the crease has its own) and a mesh vertex has one normal, so these get
//     the angle-weighted average of the facet corners around them instead, as do
//     vertices the masks do not cover (Catmull-Clark valence 2, non-quad faces, a ring
//     with two holes, valence above kMaxValence, degenerate tangents). For interior
//     Crease and Corner vertices evaluate() can also give each sector between the
//     sharp edges its one-sided limit normal (qe::Mesh::sector_normal, which the
//     renderer's crease split uses): the boundary masks over that sector alone (crease
//     masks at a Crease vertex, corner masks at a Corner), since on each side of
//     infinitely sharp edges the surface refines as if cut open along them.
//     OpenSubdiv's Limit() returns one of these (at a crease the sector from its first
//     crease edge to its second, at a corner the one of its first two edges).
// Only the normalised direction is used, so the masks' scale factors do not matter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/mesh.h"

namespace slv::algo::subdiv {

struct LimitNormalCounts {
  size_t limit = 0;            // vertices with a limit normal from the masks
  size_t averaged = 0;         // vertices given the averaged facet normal (see above)
  size_t sector_vertices = 0;  // of those, interior creases and corners given a normal per sector
};

// Rings larger than this get the averaged normal (a fixed buffer keeps the loop free
// of allocation; such valences do not occur after refinement unless the cage has them).
inline constexpr int kMaxValence = 64;

// The per-topology part, kept between position updates. Vertices on a boundary, on a
// sharp edge or sharp themselves take the careful path (the rules above, walking the
// quad-edge rings). The others, almost all of a refined mesh, take the smooth masks
// over their ring as prepare() wrote it into one flat index table: the quad-edge walk
// is a chain of dependent loads (slow), the table a sequential read whose position
// loads can all be in flight at once, so an update costs about one table sweep.
class LimitNormals {
 public:
  // m must be a refined mesh of the scheme (quads for Catmull-Clark, triangles for
  // Loop); again after every change of its topology or sharpness.
  void prepare(const qe::Mesh& m, bool catmull_clark);
  // Fills out[v] (resized to m's vertex count) with the unit normal of every vertex;
  // vertices without edges get (0, 0, 1). With `sectors`, also the one-sided normals of
  // the interior crease and corner vertices, in qe::Mesh::sector_normal's form (each
  // sharp quarter-edge out of such a vertex with the normal of the sector it begins;
  // sorted).
  // Two threads on large meshes (util::parallel_halves); the result does not depend on
  // it.
  LimitNormalCounts evaluate(const qe::Mesh& m, std::vector<glm::dvec3>& out,
                             std::vector<std::pair<qe::QEdge, glm::dvec3>>* sectors = nullptr) const;

 private:
  void write_rings(const qe::Mesh& m, const std::vector<uint8_t>& careful, size_t lo, size_t hi,
                   std::vector<uint32_t>& table);

  // Row of a plain vertex: its n ring vertices [+ the n opposite ones (Catmull-Clark)];
  // of a careful vertex: empty. Vertices below split_ are in ring_[0], the others in
  // ring_[1] (written by the second thread); ring_begin_[v] is the row's offset in its
  // table, except that the first row of ring_[1] starts at 0 (ring_begin_[split_]
  // holds the end of ring_[0]).
  std::vector<uint32_t> ring_begin_;  // per vertex + 1
  std::vector<uint32_t> ring_[2];
  size_t split_ = 0;
  bool catmull_clark_ = true;
};

// prepare + evaluate, for one-off use.
LimitNormalCounts limit_normals(const qe::Mesh& m, bool catmull_clark, std::vector<glm::dvec3>& out);

}  // namespace slv::algo::subdiv
