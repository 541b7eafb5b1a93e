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
#include "quadedge/mesh_access.h"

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
  // vmap[v], and its faces: every Lnext orbit one face, a facet when it is a triangle
  // with ccw(org, dest, apex) over local ids, else a hole. Edge, face and ring order
  // are those of qe::Mesh::rebuild_faces over the same edges, done here because the
  // orbits are cheaper to walk in these compact records than in the kernel's.
  template <class Ccw>
  void write_to(qe::Mesh& out, const std::vector<uint32_t>& vmap, Ccw&& ccw) const {
    std::vector<uint32_t> dense;
    write_edges(out, vmap, dense);
    write_faces(out, dense, [&](H e) {
      const H e1 = lnext(e), e2 = lnext(e1);
      return lnext(e2) == e && ccw(org(e), dest(e), dest(e1));
    });
  }

 private:
  void write_edges(qe::Mesh& out, const std::vector<uint32_t>& vmap,
                   std::vector<uint32_t>& dense) const;
  template <class IsFacet>
  void write_faces(qe::Mesh& out, const std::vector<uint32_t>& dense, IsFacet&& is_facet) const;

  struct Rec {
    H onext = kNil, oprev = kNil;
    uint32_t org = kNil;
  };
  std::vector<Rec> rec_;
  uint32_t free_ = kNil;
  size_t live_ = 0;
};

template <class IsFacet>
void FlatMesh::write_faces(qe::Mesh& out, const std::vector<uint32_t>& dense,
                           IsFacet&& is_facet) const {
  out.face_hole.clear();
  out.face_surface.clear();
  qe::MeshAccess::face_edge(out).clear();
  auto& og = qe::MeshAccess::org(out);
  auto& fe = qe::MeshAccess::face_edge(out);
  auto quarter = [&](H h) { return 4 * dense[h >> 1] + 2 * (h & 1); };
  std::vector<uint8_t> seen(rec_.size(), 0);
  for (H start = 0; start < rec_.size(); ++start) {
    if (seen[start] || dense[start >> 1] == kNil) continue;
    const qe::Index f = out.add_face(!is_facet(start));
    H e = start;
    do {
      seen[e] = 1;
      og[qe::invrot(quarter(e))] = f;  // the dual half left of e: its face
      e = lnext(e);
    } while (e != start);
    fe[f] = quarter(start);
  }
}

}  // namespace slv::nodes::dt
