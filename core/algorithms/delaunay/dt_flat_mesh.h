// A scratch edge structure for building a planar triangulation fast (divide and
// conquer), then writing it once into a qe::Mesh.
//
// Same operators and names as qe::Mesh (make_edge, splice, connect, delete_edge,
// onext, oprev, lnext, rprev, org, dest), so the algorithms are written as templates
// over the mesh type (instantiated on FlatMesh only), but it keeps only what a
// triangulation build needs:
//   - half-edges only, named like the kernel's primal quarter-edges (h = 4 * edge +
//     0 or 2, so qe::sym, qe::edge_of and qe::primal apply), no dual quarter-edges: the
//     rings around vertices are doubly linked (onext and oprev stored), which gives
//     every walk the build needs: lnext(e) = oprev(sym e), rprev(e) = onext(sym e);
//   - one flat, pre-reserved array of 12-byte records on huge pages (no per-edge
//     allocation, no vector growth, few page faults), and a free list threaded
//     through the records of deleted edges;
//   - split(): a second FlatMesh over a disjoint range of the same records, with its
//     own allocation, so two sub-triangulations can be built by two threads at once;
//     join() gives its records back for the merge of the two;
//   - no vertex -> edge map and no faces (the algorithms keep the edges they need).
// write_to() then fills the kernel's arrays in one pass (dual rings derived from the
// primal ones, as the kernel's own bulk builders do).
#pragma once

#include <cstdint>
#include <vector>

#include "quadedge/mesh.h"
#include "quadedge/mesh_access.h"

namespace slv::algo::dt {

// Aligned to a cache line: a split part is built by another thread beside its parent
// (both usually on the stack, side by side), and each make_edge / delete_edge writes
// the allocation state; sharing a line, the two cores would pass it back and forth
// on every edge (measured: the two-thread build no faster than one thread).
class alignas(64) FlatMesh {
 public:
  using H = qe::QEdge;  // a half-edge: a primal quarter-edge name (qe::sym applies)
  static constexpr H kNil = qe::kNone;

  FlatMesh() = default;  // no storage: only to be the part of a split()
  explicit FlatMesh(size_t edges_hint);
  ~FlatMesh();
  FlatMesh(const FlatMesh&) = delete;
  FlatMesh& operator=(const FlatMesh&) = delete;

  // Hands the unused records from edge `at` on to `part` (an empty FlatMesh), which
  // then allocates from them alone while this one allocates below `at`: the two share
  // the record array but never a record, so two threads may build in them at once.
  // Neither may outgrow its range (the caller sizes them: a triangulation of k points
  // never has more than 3k edges at once with exact signs). join(part) takes the
  // records back (its edges, its free list and its unused range), after which this
  // mesh allocates from both ranges and `part` is empty again.
  void split(FlatMesh& part, size_t at);
  void join(FlatMesh& part);

  H make_edge() {
    uint32_t e;
    if (free_ != kNil) {
      e = free_;
      free_ = rec_[2 * e].oprev;
    } else if (next_ < end_) {
      e = next_++;
    } else {
      e = fresh_edge_slow();
    }
    const H h = qe::primal(e);
    rec_[2 * e] = {h, h, kNil};
    rec_[2 * e + 1] = {h + 2, h + 2, kNil};
    ++live_;
    return h;
  }
  // Guibas-Stolfi Splice restricted to the primal rings: exchanges onext(a), onext(b).
  void splice(H a, H b) {
    const H al = r(a).onext, be = r(b).onext;
    r(a).onext = be;
    r(b).onext = al;
    r(be).oprev = a;
    r(al).oprev = b;
  }
  H connect(H a, H b) {
    const H e = make_edge();
    r(e).org = dest(a);
    r(qe::sym(e)).org = org(b);
    splice(e, lnext(a));
    splice(qe::sym(e), b);
    return e;
  }
  void delete_edge(H e) {
    splice(e, oprev(e));
    splice(qe::sym(e), oprev(qe::sym(e)));
    const qe::Index ed = qe::edge_of(e);
    rec_[2 * ed].onext = kNil;  // marks the record dead
    rec_[2 * ed].oprev = free_;
    free_ = ed;
    --live_;
  }
  // Flips the diagonal e of the two triangles beside it (qe::Mesh::swap's operations).
  void swap(H e) {
    const H a = oprev(e), b = oprev(qe::sym(e));
    splice(e, a);
    splice(qe::sym(e), b);
    splice(e, lnext(a));
    splice(qe::sym(e), lnext(b));
    r(e).org = dest(a);
    r(qe::sym(e)).org = dest(b);
  }

  H onext(H e) const { return r(e).onext; }
  H oprev(H e) const { return r(e).oprev; }
  H lnext(H e) const { return r(qe::sym(e)).oprev; }
  H rprev(H e) const { return r(qe::sym(e)).onext; }
  H lprev(H e) const { return qe::sym(r(e).onext); }
  uint32_t org(H e) const { return r(e).org; }
  uint32_t dest(H e) const { return r(qe::sym(e)).org; }
  void set_org(H e, uint32_t v) { r(e).org = v; }
  void set_dest(H e, uint32_t v) { r(qe::sym(e)).org = v; }

  size_t live_edges() const { return live_; }
  // Every edge below this is alive or dead (deleted, or unused between two ranges).
  size_t edge_capacity() const { return next2_ > next_ ? next2_ : next_; }
  bool edge_alive(uint32_t ed) const { return rec_[2 * size_t(ed)].onext != kNil; }

  // Writes the edges into `out` (no edges yet; its vertices exist), vertex v becoming
  // vmap[v], and its faces: every Lnext orbit one face, a facet when it is a triangle
  // with ccw(org, dest, apex) over local ids, else a hole. Edge, face and ring order
  // are those of qe::Mesh::rebuild_faces over the same edges, done here because the
  // orbits are cheaper to walk in these compact records than in the kernel's.
  // `pts` (local ids) is only prefetched from, ahead of the ccw tests.
  // Compacts the records first (so this consumes the scratch's free list).
  // both(f, g) runs two independent steps (in two threads, or one after the other):
  // compacting beside sizing the output's edge arrays, then the rings beside the
  // origins and faces. The result is the same either way.
  template <class Ccw, class Both>
  void write_to(qe::Mesh& out, const std::vector<uint32_t>& vmap, Ccw&& ccw, Both&& both,
                const void* pts = nullptr, size_t pt_size = 0) {
    const size_t edges = live_;
    both([&] { compact(); }, [&] { qe::MeshAccess::allocate_edges(out, edges); });
    // write_rings writes onext and the vertex edges, write_faces the origins (primal
    // and dual) and the face arrays: no array is written by both, so no cache line.
    both([&] { write_rings(out, vmap); },
         [&] { write_faces(out, vmap, ccw, static_cast<const char*>(pts), pt_size); });
  }

 private:
  // Moves the last live records into the holes of deleted ones, so that the live
  // edges are 0..live-1 and every half-edge's name is its quarter-edge in the output.
  void compact();
  // Into edge arrays already sized for edge_capacity() edges (allocate_edges).
  void write_rings(qe::Mesh& out, const std::vector<uint32_t>& vmap) const;
  template <class Ccw>
  void write_faces(qe::Mesh& out, const std::vector<uint32_t>& vmap, Ccw&& ccw,
                   const char* pts, size_t pt_size) const;

  struct Rec {
    H onext = kNil, oprev = kNil;
    uint32_t org = kNil;
  };
  // The next record when the free list and the first range are used up: the second
  // range (after a join), else more storage (never while split: the ranges are fixed).
  uint32_t fresh_edge_slow();
  void allocate(size_t edges);  // storage for `edges` edges (uninitialised)
  void release();
  Rec& r(H h) { return rec_[h >> 1]; }
  const Rec& r(H h) const { return rec_[h >> 1]; }
  Rec* rec_ = nullptr;  // 2 records per edge; owned unless this is a split part
  size_t cap_ = 0;      // edges in the storage (owner only)
  bool owner_ = false, split_ = false;
  uint32_t free_ = kNil;
  uint32_t next_ = 0, end_ = 0;    // unused edges [next_, end_)
  uint32_t next2_ = 0, end2_ = 0;  // after a join: the part's unused edges
  size_t live_ = 0;
};

template <class Ccw>
void FlatMesh::write_faces(qe::Mesh& out, const std::vector<uint32_t>& vmap, Ccw&& ccw,
                           const char* pts, size_t pt_size) const {
  out.face_hole.clear();
  out.face_surface.clear();
  qe::MeshAccess::face_edge(out).clear();
  auto& og = qe::MeshAccess::org(out);
  auto& fe = qe::MeshAccess::face_edge(out);
  // A half-edge already has its face when its dual quarter-edge has an origin
  // (allocate_edges left them all kNone): no separate "seen" array. Every half-edge
  // is in one orbit, so this also writes every primal origin once.
  const H end = H(4 * edge_capacity());
  // The orbit walks are cache misses: two stages of prefetch, 2 * kAhead half-edges
  // ahead the record of lnext (whose own record is next to this one's), kAhead ahead
  // what the triangle's writes need from there (lnext of that, the origins' entries).
  constexpr H kAhead = 2 * 16;
  for (H start = 0; start < end; start += 2) {
    if (start + 2 * kAhead < end) __builtin_prefetch(&rec_[lnext(start + 2 * kAhead) >> 1]);
    if (start + kAhead < end) {
      const H ahead = start + kAhead;
      const H a1 = lnext(ahead), a2 = lnext(a1);
      __builtin_prefetch(&rec_[a2 >> 1]);
      __builtin_prefetch(&og[a1], 1);
      __builtin_prefetch(&og[a2], 1);
      __builtin_prefetch(&vmap[org(a1)]);
      if (pts) {
        __builtin_prefetch(pts + size_t(org(ahead)) * pt_size);
        __builtin_prefetch(pts + size_t(dest(ahead)) * pt_size);
        __builtin_prefetch(pts + size_t(dest(a1)) * pt_size);
      }
    }
    if (og[qe::invrot(start)] != qe::kNone) continue;
    const H e1 = lnext(start), e2 = lnext(e1);
    if (lnext(e2) == start) {  // a triangle (almost every orbit): one walk
      const qe::Index f = out.add_face(!ccw(org(start), dest(start), dest(e1)));
      for (H e : {start, e1, e2}) {
        og[e] = vmap[org(e)];
        og[qe::invrot(e)] = f;  // e's left face
      }
      fe[f] = start;
      continue;
    }
    const qe::Index f = out.add_face(true);
    H e = start;
    do {
      og[e] = vmap[org(e)];
      og[qe::invrot(e)] = f;
      e = lnext(e);
    } while (e != start);
    fe[f] = start;
  }
}

}  // namespace slv::algo::dt
