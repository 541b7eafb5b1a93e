#include "algorithms/subdivision/primal_child_mesh.h"

#include <algorithm>

#include "algorithms/subdivision/level_mesh.h"
#include "quadedge/mesh_access.h"

namespace slv::algo::subdiv {

namespace {

using qe::MeshAccess;
using qe::QEdge;

struct Writer {
  QEdge* onext;
  uint32_t* org;
  // One child face: corner i starts at vertex v[i] along quarter-edge q[i]. Writes the
  // primal Onext (Lprev(e) = Sym(Onext(e))), the dual one that follows from it
  // (Onext(Rot(n)) = InvRot(p) for n = Onext(p), MeshAccess::derive_dual_onext), the
  // origins and the left face.
  template <int N>
  void face(uint32_t f, const uint32_t (&v)[N], const QEdge (&q)[N]) const {
    for (int i = 0; i < N; ++i) {
      const QEdge n = qe::sym(q[(i + N - 1) % N]);
      org[q[i]] = v[i];
      onext[q[i]] = n;
      onext[qe::rot(n)] = qe::invrot(q[i]);
      org[qe::invrot(q[i])] = f;
    }
  }
  // A boundary quarter-edge p (its left face is the hole) leaving v, followed by n.
  void boundary(QEdge p, uint32_t v, QEdge n) const {
    org[p] = v;
    onext[p] = n;
    onext[qe::rot(n)] = qe::invrot(p);
    org[qe::invrot(p)] = qe::kNone;  // the hole, assigned below
  }
};

}  // namespace

ChildMeshWriter::ChildMeshWriter(const Level& parent, Split split, qe::Mesh& out)
    : p_(parent), out_(out), quads_(split == Split::Quad) {}

bool ChildMeshWriter::prepare(bool known_closed) {
  const Level& p = p_;
  qe::Mesh& out = out_;
  if (p.has_holes()) return false;
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t nc = static_cast<uint32_t>(p.face_verts.size());
  if (!quads_ && nc != 3 * nf) return false;

  // Parent boundary corners (boundary_corners); a bow-tie vertex takes the fallback.
  if (known_closed) {
    bout_.clear();
    bin_.clear();
  } else if (!boundary_corners(p, bout_, bin_)) {
    return false;
  }

  // Child numbering (refine_primal.cpp): vertices = parent vertices, [quads: face
  // points,] edge points; edges = the two halves of each parent edge, then the edges
  // inside each parent face; faces = one per parent corner [triangles: + the middle].
  F0_ = nv;
  E0_ = quads_ ? nv + nf : nv;
  I0_ = 2 * ne;
  cv_ = quads_ ? nv + nf + ne : nv + ne;
  ce_ = quads_ ? 2 * ne + nc : 2 * ne + 3 * nf;
  cf_ = quads_ ? nc : 4 * nf;

  // Every quarter-edge, vertex and face entry is written below, so arrays already at
  // their size are overwritten in place. A mesh with freed records (not one of ours)
  // gets fresh edge arrays.
  out.normal.clear();
  out.sector_normal.clear();
  out.texcoord.clear();
  if (out.edge_capacity() != ce_ || MeshAccess::live_edges(out) != ce_) MeshAccess::allocate_edges(out, ce_);
  big_resize(out.edge_sharpness, ce_);
  big_resize(MeshAccess::vertex_edge(out), cv_);
  big_resize(out.vertex_corner, cv_);
  big_resize(out.vertex_sharpness, cv_);
  big_resize(MeshAccess::face_edge(out), cf_);
  big_resize(out.face_hole, cf_);
  big_resize(out.face_surface, cf_);
  return true;
}

void ChildMeshWriter::write(uint32_t part, uint32_t parts) {
  const Level& p = p_;
  qe::Mesh& out = out_;
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t F0 = F0_, E0 = E0_, I0 = I0_;
  auto range = [&](uint32_t n, uint32_t& lo, uint32_t& hi) {
    lo = uint32_t(uint64_t(n) * part / parts);
    hi = uint32_t(uint64_t(n) * (part + 1) / parts);
  };
  const Writer w{MeshAccess::onext(out).data(), MeshAccess::org(out).data()};
  QEdge* vedge = MeshAccess::vertex_edge(out).data();
  QEdge* fe = MeshAccess::face_edge(out).data();
  uint32_t lo, hi;
  // Facets, surface "inherit" (-1): plain fills (memset speed, no read of the old data).
  range(cf_, lo, hi);
  std::fill(out.face_hole.begin() + lo, out.face_hole.begin() + hi, uint8_t(0));
  std::fill(out.face_surface.begin() + lo, out.face_surface.begin() + hi, int32_t(-1));
  range(nf, lo, hi);
  if (quads_) {
    for (uint32_t f = lo; f < hi; ++f) {
      const uint32_t b = p.face_begin[f], n = p.face_size(f);
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t k = b + i, kp = b + (i + n - 1) % n;
        const uint32_t v = p.face_verts[k], e = p.face_edges[k], ep = p.face_edges[kp];
        // v -> edge point of e -> face point -> edge point of ep -> v.
        const QEdge q0 = qe::primal(half_leaving(p, k));
        w.face<4>(k, {v, E0 + e, F0 + f, E0 + ep},
                  {q0, qe::primal(I0 + k), qe::sym(qe::primal(I0 + kp)), qe::sym(qe::primal(half_entering(p, kp, v)))});
        fe[k] = q0;
      }
      vedge[F0 + f] = qe::sym(qe::primal(I0 + b));  // interior edge (edge point, face point)
    }
  } else {
    for (uint32_t f = lo; f < hi; ++f) {
      const uint32_t b = p.face_begin[f];
      const uint32_t v[3] = {p.face_verts[b], p.face_verts[b + 1], p.face_verts[b + 2]};
      const uint32_t e[3] = {p.face_edges[b], p.face_edges[b + 1], p.face_edges[b + 2]};
      const uint32_t i0 = I0 + 3 * f;  // interior edge i0 + k joins the edge points of e[k] and e[k-1]
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t kp = (k + 2) % 3;
        const QEdge q0 = qe::primal(half_leaving(p, b + k));
        w.face<3>(4 * f + k, {v[k], E0 + e[k], E0 + e[kp]},
                  {q0, qe::primal(i0 + k), qe::sym(qe::primal(half_entering(p, b + kp, v[k])))});
        fe[4 * f + k] = q0;
      }
      w.face<3>(4 * f + 3, {E0 + e[0], E0 + e[1], E0 + e[2]},
                {qe::sym(qe::primal(i0 + 1)), qe::sym(qe::primal(i0 + 2)), qe::sym(qe::primal(i0))});
      fe[4 * f + 3] = qe::sym(qe::primal(i0 + 1));
    }
  }
  // Vertex edges by formula (not "the last corner written"), so the result does not
  // depend on how the work is split: an edge point leaves along its half 2e's reverse,
  // a parent vertex along the half of its first incident edge.
  float* esharp = out.edge_sharpness.data();
  range(ne, lo, hi);
  for (uint32_t e = lo; e < hi; ++e) {
    vedge[E0 + e] = qe::sym(qe::primal(2 * e));
    const float s = p.is_boundary_edge(e) ? 0.0f : decay(p.edge_sharpness[e]);
    esharp[2 * e] = esharp[2 * e + 1] = s;
  }
  range(ce_ - 2 * ne, lo, hi);
  std::fill(esharp + 2 * ne + lo, esharp + 2 * ne + hi, 0.0f);
  range(nv, lo, hi);
  for (uint32_t v = lo; v < hi; ++v) {
    vedge[v] = p.valence(v) == 0 ? qe::kNone : qe::primal(half_at(p, p.vedges[p.vedge_begin[v]], v));
    out.vertex_corner[v] = p.vertex_corner[v];
    out.vertex_sharpness[v] = decay(p.vertex_sharpness[v]);
  }
  range(cv_ - nv, lo, hi);
  for (uint32_t v = nv + lo; v < nv + hi; ++v) {
    out.vertex_corner[v] = 0;
    out.vertex_sharpness[v] = 0.0f;
  }
}

void ChildMeshWriter::finish() {
  const Level& p = p_;
  qe::Mesh& out = out_;
  const Writer w{MeshAccess::onext(out).data(), MeshAccess::org(out).data()};
  // The child face of parent corner c, and its first (leaving the corner's vertex) and
  // last (entering it) quarter-edges, both along the parent edges.
  auto prev_corner = [&](uint32_t c, uint32_t f) {
    const uint32_t b = p.face_begin[f];
    return c == b ? p.face_begin[f + 1] - 1 : c - 1;
  };
  auto next_corner = [&](uint32_t c, uint32_t f) { return c + 1 == p.face_begin[f + 1] ? p.face_begin[f] : c + 1; };
  auto q_first = [&](uint32_t c) { return qe::primal(half_at(p, p.face_edges[c], p.face_verts[c])); };
  auto q_last = [&](uint32_t c, uint32_t f) {
    return qe::sym(qe::primal(half_at(p, p.face_edges[prev_corner(c, f)], p.face_verts[c])));
  };
  // Boundary: the reverse of the in-edge leaves v with the hole on its left; across the
  // hole, counter-clockwise, comes the out-edge (as level_to_mesh.cpp).
  for (uint32_t v = 0; v < bout_.size(); ++v) {
    if (bout_[v] == kNoIndex) continue;
    const uint32_t c = bout_[v], f = p.edge_faces[2 * p.face_edges[c]], cn = next_corner(c, f);
    const uint32_t cin = bin_[v], fin = p.edge_faces[2 * p.face_edges[cin]];
    w.boundary(qe::sym(q_last(next_corner(cin, fin), fin)), v, q_first(c));  // at the parent vertex
    w.boundary(qe::sym(q_first(c)), E0_ + p.face_edges[c], q_last(cn, f));    // at the edge point of v's out-edge
  }
  for (uint32_t v = 0; v < bout_.size(); ++v)  // one hole per boundary loop
    if (bout_[v] != kNoIndex) close_boundary_loop(out, qe::sym(q_first(bout_[v])));
}

bool primal_child_mesh(const Level& parent, Split split, qe::Mesh& out) {
  ChildMeshWriter m(parent, split, out);
  if (!m.prepare()) return false;
  big_resize(out.position, m.child_vertices());
  m.write(0, 1);
  m.finish();
  return true;
}

}  // namespace slv::algo::subdiv
