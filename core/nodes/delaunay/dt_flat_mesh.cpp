#include "nodes/delaunay/dt_flat_mesh.h"

#include "quadedge/big_arrays.h"
#include "quadedge/mesh_access.h"

namespace slv::nodes::dt {

FlatMesh::FlatMesh(size_t edges_hint) { qe::reserve_big(rec_, 2 * edges_hint); }

void FlatMesh::write_edges(qe::Mesh& out, const std::vector<uint32_t>& vmap,
                           std::vector<uint32_t>& dense) const {
  using qe::MeshAccess;
  const uint32_t cap = uint32_t(rec_.size() / 2);
  // Dense output ids for the live records (the free list leaves a few gaps).
  dense.resize(cap);
  uint32_t k = 0;
  for (uint32_t e = 0; e < cap; ++e) dense[e] = rec_[2 * e].onext != kNil ? k++ : kNil;
  MeshAccess::allocate_edges(out, k);
  auto& on = MeshAccess::onext(out);
  auto& og = MeshAccess::org(out);
  auto& ve = MeshAccess::vertex_edge(out);
  for (uint32_t e = 0; e < cap; ++e) {
    if (dense[e] == kNil) continue;
    for (uint32_t s = 0; s < 2; ++s) {
      const Rec& r = rec_[2 * e + s];
      const qe::QEdge q = 4 * dense[e] + 2 * s;
      on[q] = 4 * dense[r.onext >> 2] + (r.onext & 2);
      const uint32_t v = vmap[r.org];
      og[q] = v;
      ve[v] = q;
    }
  }
  MeshAccess::derive_dual_onext(out);
}

}  // namespace slv::nodes::dt
