// Raw access to qe::Mesh's arrays for the bulk writers of whole meshes: they write
// onext/org for every quarter-edge at once (far faster than one MakeEdge/Splice per
// edge) and must leave the invariants of checks.h holding (debug builds check them
// after every node evaluation). Nothing else may use this. The users, all of them
// (tests/unit/quadedge/mesh_access_users.sh fails when the tree disagrees):
//   core/quadedge/builder.cpp                     facet lists -> mesh (build_mesh)
//   core/algorithms/container/dual.cpp            the dual: edge records rotated in bulk
//   core/algorithms/container/mirror.cpp          the mirror: every ring reversed in bulk
//   core/algorithms/delaunay/dt_common.cpp        the triangulations' output buffers
//   core/algorithms/delaunay/dt_flat_mesh.h       the Delaunay scratch mesh written out
//   core/algorithms/delaunay/dt_flat_mesh.cpp     (the same)
//   core/algorithms/subdivision/level_mesh.cpp    a refined level's mesh
//   core/algorithms/subdivision/primal_child_mesh.cpp  a primal scheme's child mesh
#pragma once

#include <cassert>
#include <vector>

#include "quadedge/big_arrays.h"
#include "quadedge/mesh.h"

namespace slv::qe {

struct MeshAccess {
  static std::vector<QEdge>& onext(Mesh& m) { return m.onext_; }
  static std::vector<Index>& org(Mesh& m) { return m.org_; }
  static std::vector<QEdge>& vertex_edge(Mesh& m) { return m.vertex_edge_; }
  static std::vector<QEdge>& face_edge(Mesh& m) { return m.face_edge_; }
  static size_t& live_edges(Mesh& m) { return m.live_edges_; }

  // Allocates `edges` live records (onext/org undefined until written) after clear().
  static void allocate_edges(Mesh& m, size_t edges) {
    assign_big(m.onext_, 4 * edges, kNone);
    assign_big(m.org_, 4 * edges, kNone);
    assign_big(m.edge_sharpness, edges, 0.0f);
    m.free_edges_.clear();
    m.live_edges_ = edges;
  }
  // Sizes the vertex arrays to m.position (new entries: no edge, smooth).
  static void size_vertices(Mesh& m) {
    m.vertex_edge_.resize(m.position.size(), kNone);
    m.vertex_corner.resize(m.position.size(), 0);
    m.vertex_sharpness.resize(m.position.size(), 0.0f);
  }
  // The dual rings follow from the primal ones: Oprev(e) = Rot(Onext(Rot(e))), so for
  // every primal p with n = Onext(p): Onext(Rot(n)) = InvRot(p).
  static void derive_dual_onext(Mesh& m) {
    const size_t q = m.onext_.size();
    for (QEdge p = 0; p < q; p += 2) {
      if (m.onext_[p] == kNone) continue;  // a freed record
      // The primal rings must be written first, within the records and of primal kind.
      assert(m.onext_[p] < q && is_primal(m.onext_[p]) && "derive_dual_onext: a primal Onext is not written");
      m.onext_[rot(m.onext_[p])] = invrot(p);
    }
  }
};

}  // namespace slv::qe
