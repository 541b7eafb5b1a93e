#include "algorithms/delaunay/dt_flat_mesh.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "quadedge/mesh_access.h"

namespace slv::algo::dt {

FlatMesh::FlatMesh(size_t edges_hint) : owner_(true) {
  allocate(std::max<size_t>(edges_hint, 16));
  end_ = uint32_t(cap_);
}

FlatMesh::~FlatMesh() { release(); }

void FlatMesh::allocate(size_t edges) {
  // Uninitialised (make_edge writes a record whole before anything reads it), and on
  // huge pages where the allocator maps it freshly (as quadedge/big_arrays.h does).
  // When the allocator keeps freed memory (the viewer's setting) a rebuild reuses
  // 4 KB heap pages instead; mapping the records here to have huge pages always was
  // tried and measured no faster there (the saved TLB misses about pay for the fresh
  // pages' faults), so they come from the allocator like the rest.
  const size_t bytes = edges * 2 * sizeof(Rec);
  rec_ = static_cast<Rec*>(::operator new(bytes));
  cap_ = edges;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr size_t kHuge = size_t(2) << 20;
  if (bytes < 2 * kHuge) return;
  const uintptr_t b = reinterpret_cast<uintptr_t>(rec_);
  const uintptr_t lo = (b + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t hi = (b + bytes) & ~(kHuge - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#endif
}

void FlatMesh::release() {
  if (owner_) ::operator delete(rec_);
  rec_ = nullptr;
}

void FlatMesh::split(FlatMesh& part, size_t at) {
  // The part starts empty over [at, end_); this mesh keeps [next_, at).
  part.rec_ = rec_;
  part.owner_ = false;
  part.free_ = kNil;
  part.next_ = uint32_t(std::max<size_t>(at, next_));
  part.end_ = end_;
  part.next2_ = part.end2_ = 0;
  part.live_ = 0;
  part.split_ = true;
  end_ = part.next_;
  split_ = true;
}

void FlatMesh::join(FlatMesh& part) {
  // This mesh's unused records below the part's range become dead ones (they are
  // handed out first from here on: make_edge writes them whole), so that every edge
  // below edge_capacity() is alive or dead.
  for (uint32_t e = next_; e < end_; ++e) rec_[2 * size_t(e)].onext = kNil;
  next2_ = part.next_;
  end2_ = part.end_;
  if (free_ == kNil) {
    free_ = part.free_;
  } else if (part.free_ != kNil) {  // append the part's free list to this one
    uint32_t t = free_;
    while (rec_[2 * size_t(t)].oprev != kNil) t = rec_[2 * size_t(t)].oprev;
    rec_[2 * size_t(t)].oprev = part.free_;
  }
  live_ += part.live_;
  part.rec_ = nullptr;
  part.free_ = kNil;
  part.next_ = part.end_ = part.next2_ = part.end2_ = 0;
  part.live_ = 0;
  part.split_ = false;
  split_ = false;
}

uint32_t FlatMesh::fresh_edge_slow() {
  if (next2_ < end2_) return next2_++;
  // A split range is sized for exact signs; only contradictory FLOAT_NAIVE signs
  // could exceed it, and the caller does not split those (divide_and_conquer).
  if (split_ || !owner_) std::abort();
  // More storage: every edge is handed out (both ranges are used up), so the new
  // range is everything above the old storage.
  Rec* old = rec_;
  const size_t old_cap = cap_;
  allocate(2 * old_cap);
  std::memcpy(static_cast<void*>(rec_), old, old_cap * 2 * sizeof(Rec));
  ::operator delete(old);
  next_ = uint32_t(old_cap);
  end_ = uint32_t(cap_);
  next2_ = end2_ = 0;
  return next_++;
}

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
  next_ = hi;  // the storage beyond is unused again
  end_ = uint32_t(cap_);
  next2_ = end2_ = 0;
  free_ = kNil;
}

void FlatMesh::write_rings(qe::Mesh& out, const std::vector<uint32_t>& vmap) const {
  using qe::MeshAccess;
  const uint32_t cap = uint32_t(edge_capacity());  // all live (compact)
  auto& on = MeshAccess::onext(out);
  auto& ve = MeshAccess::vertex_edge(out);
  for (H q = 0; q < 4 * cap; q += 2) {
    const Rec& rc = r(q);
    on[q] = rc.onext;
    // The dual rings follow from Oprev(e) = Rot(Onext(Rot(e))), i.e. Onext(Rot(e)) =
    // InvRot(Oprev(e)); oprev is stored, so every edge's four entries are written from
    // its own records, in order (derive_dual_onext scatters them instead).
    on[qe::rot(q)] = qe::invrot(rc.oprev);
    ve[vmap[rc.org]] = q;  // (the last edge out of each vertex, as the kernel's builders)
  }
}

}  // namespace slv::algo::dt
