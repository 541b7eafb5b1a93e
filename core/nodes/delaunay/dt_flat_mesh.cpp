#include "nodes/delaunay/dt_flat_mesh.h"

#include "quadedge/big_arrays.h"
#include "quadedge/mesh_access.h"

namespace slv::nodes::dt {

FlatMesh::FlatMesh(size_t edges_hint) { qe::reserve_big(rec_, 2 * edges_hint); }

void FlatMesh::compact() {
  uint32_t lo = 0, hi = uint32_t(edge_capacity());
  while (true) {
    while (lo < hi && edge_alive(lo)) ++lo;
    while (hi > lo && !edge_alive(hi - 1)) --hi;
    if (lo >= hi) break;
    // Move edge hi - 1 into the hole at lo. Its half-edges are referenced exactly by
    // onext of their oprev and oprev of their onext (the rings are doubly linked).
    const uint32_t from = hi - 1, to = lo;
    auto moved = [&](H x) { return qe::edge_of(x) == from ? qe::primal(to) | (x & 2) : x; };
    rec_[2 * to] = rec_[2 * from];
    rec_[2 * to + 1] = rec_[2 * from + 1];
    for (uint32_t s = 0; s < 2; ++s) {
      Rec& q = rec_[2 * to + s];
      q.onext = moved(q.onext);
      q.oprev = moved(q.oprev);
    }
    for (uint32_t s = 0; s < 2; ++s) {
      const H h = qe::primal(to) + 2 * s;
      const Rec q = rec_[2 * to + s];
      r(q.onext).oprev = h;
      r(q.oprev).onext = h;
    }
    rec_[2 * from].onext = kNil;
    --hi;
    ++lo;
  }
  rec_.resize(2 * size_t(hi));
  free_ = kNil;
}

void FlatMesh::write_edges(qe::Mesh& out, const std::vector<uint32_t>& vmap) const {
  using qe::MeshAccess;
  const uint32_t cap = uint32_t(edge_capacity());  // all live (compact)
  MeshAccess::allocate_edges(out, cap);
  auto& on = MeshAccess::onext(out);
  auto& og = MeshAccess::org(out);
  auto& ve = MeshAccess::vertex_edge(out);
  for (H q = 0; q < 4 * cap; q += 2) {
    const Rec& rc = r(q);
    on[q] = rc.onext;
    // The dual rings follow from Oprev(e) = Rot(Onext(Rot(e))), i.e. Onext(Rot(e)) =
    // InvRot(Oprev(e)); oprev is stored, so every edge's four entries are written from
    // its own records, in order (derive_dual_onext scatters them instead).
    on[qe::rot(q)] = qe::invrot(rc.oprev);
    const uint32_t v = vmap[rc.org];
    og[q] = v;
    ve[v] = q;
  }
}

}  // namespace slv::nodes::dt
