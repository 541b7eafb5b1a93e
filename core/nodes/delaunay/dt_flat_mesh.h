// A scratch edge structure for building a planar triangulation fast (divide and
// conquer), then writing it once into a qe::Mesh.
//
// Same operators and names as qe::Mesh (make_edge, splice, connect, delete_edge,
// onext, oprev, lnext, rprev, org, dest), so the algorithms are templates over either,
// but it keeps only what a triangulation build needs:
//   - half-edges h = 2 * edge + side (sym = h ^ 1), no dual quarter-edges: the rings
//     around vertices are doubly linked (onext and oprev stored), which gives every
//     walk the build needs: lnext(e) = oprev(sym e), rprev(e) = onext(sym e);
//   - one flat, pre-reserved array of 12-byte records on huge pages (no per-edge
//     allocation, no vector growth, few page faults), and a free list threaded
//     through the records of deleted edges;
//   - no vertex -> edge map and no faces.
// write_to() then fills the kernel's arrays in one pass (dual rings derived from the
// primal ones, as the kernel's own bulk builders do).
#pragma once

#include <cstdint>
#include <vector>

#include "quadedge/mesh.h"

namespace slv::nodes::dt {

class FlatMesh {
 public:
  using H = uint32_t;  // a half-edge
  static constexpr H kNil = 0xffffffffu;

  explicit FlatMesh(size_t edges_hint);

  static H sym(H e) { return e ^ 1u; }

  H make_edge() {
    uint32_t e;
    if (free_ != kNil) {
      e = free_;
      free_ = rec_[2 * e].oprev;
    } else {
      e = uint32_t(rec_.size() / 2);
      rec_.emplace_back();
      rec_.emplace_back();
    }
    const H h = 2 * e;
    rec_[h].onext = rec_[h].oprev = h;
    rec_[h + 1].onext = rec_[h + 1].oprev = h + 1;
    ++live_;
    return h;
  }
  // Guibas-Stolfi Splice restricted to the primal rings: exchanges onext(a), onext(b).
  void splice(H a, H b) {
    const H al = rec_[a].onext, be = rec_[b].onext;
    rec_[a].onext = be;
    rec_[b].onext = al;
    rec_[be].oprev = a;
    rec_[al].oprev = b;
  }
  H connect(H a, H b) {
    const H e = make_edge();
    rec_[e].org = dest(a);
    rec_[e ^ 1].org = org(b);
    splice(e, lnext(a));
    splice(e ^ 1, b);
    return e;
  }
  void delete_edge(H e) {
    splice(e, oprev(e));
    splice(e ^ 1, oprev(e ^ 1));
    const uint32_t ed = e >> 1;
    rec_[2 * ed].onext = kNil;  // marks the record dead
    rec_[2 * ed].oprev = free_;
    free_ = ed;
    --live_;
  }

  H onext(H e) const { return rec_[e].onext; }
  H oprev(H e) const { return rec_[e].oprev; }
  H lnext(H e) const { return rec_[e ^ 1].oprev; }
  H rprev(H e) const { return rec_[e ^ 1].onext; }
  H lprev(H e) const { return rec_[e].onext ^ 1; }
  uint32_t org(H e) const { return rec_[e].org; }
  uint32_t dest(H e) const { return rec_[e ^ 1].org; }
  void set_org(H e, uint32_t v) { rec_[e].org = v; }
  void set_dest(H e, uint32_t v) { rec_[e ^ 1].org = v; }

  size_t live_edges() const { return live_; }

  // Writes the edges into `out` (no edges yet; its vertices exist), vertex v becoming
  // vmap[v]. Faces are left to rebuild_faces.
  void write_to(qe::Mesh& out, const std::vector<uint32_t>& vmap) const;

 private:
  struct Rec {
    H onext = kNil, oprev = kNil;
    uint32_t org = kNil;
  };
  std::vector<Rec> rec_;
  uint32_t free_ = kNil;
  size_t live_ = 0;
};

}  // namespace slv::nodes::dt
