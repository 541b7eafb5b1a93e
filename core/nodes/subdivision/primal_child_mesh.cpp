#include "nodes/subdivision/primal_child_mesh.h"

#include "quadedge/mesh_access.h"

namespace slv::nodes::subdiv {

namespace {

using qe::MeshAccess;
using qe::QEdge;

// The child edge (a half of parent edge e) that ends at parent vertex v, as in
// refine_primal.cpp: halves 2e (from edge_verts[2e]) and 2e + 1 (from edge_verts[2e+1]),
// both directed from the parent vertex to the edge point.
inline uint32_t half_at(const Level& p, uint32_t e, uint32_t v) {
  return 2 * e + (p.edge_verts[2 * e] == v ? 0u : 1u);
}

struct Writer {
  QEdge* onext;
  uint32_t* org;
  QEdge* vedge;
  QEdge* fedge;
  // One child face: corner i starts at vertex v[i] along quarter-edge q[i].
  template <int N>
  void face(uint32_t f, const uint32_t (&v)[N], const QEdge (&q)[N]) const {
    for (int i = 0; i < N; ++i) {
      org[q[i]] = v[i];
      onext[q[i]] = qe::sym(q[(i + N - 1) % N]);  // Lprev(e) = Sym(Onext(e))
      org[qe::invrot(q[i])] = f;                   // left face
      vedge[v[i]] = q[i];
    }
    fedge[f] = q[0];
  }
};

}  // namespace

bool primal_child_mesh(const Level& p, Split split, qe::Mesh& out) {
  for (uint8_t h : p.face_hole)
    if (h) return false;
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t nc = static_cast<uint32_t>(p.face_verts.size());
  const bool quads = split == Split::Quad;
  if (!quads && nc != 3 * nf) return false;

  // Parent boundary: the corner whose edge leaves (bout) and enters (bin) each vertex
  // along its face. A vertex with two boundary fans (a bow-tie) takes the fallback.
  std::vector<uint32_t> bout, bin;
  for (uint32_t e = 0; e < ne; ++e) {
    if (!p.is_boundary_edge(e)) continue;
    if (bout.empty()) {
      bout.assign(nv, kNoIndex);
      bin.assign(nv, kNoIndex);
    }
    const uint32_t f = p.edge_faces[2 * e], c = p.corner_of_edge(f, e);
    const uint32_t u = p.face_verts[c], w = p.other_vertex(e, u);
    if (bout[u] != kNoIndex || bin[w] != kNoIndex) return false;
    bout[u] = c;
    bin[w] = c;
  }

  // Child numbering (refine_primal.cpp): vertices = parent vertices, [quads: face
  // points,] edge points; edges = the two halves of each parent edge, then the edges
  // inside each parent face; faces = one per parent corner [triangles: + the middle].
  const uint32_t F0 = nv, E0 = quads ? nv + nf : nv, I0 = 2 * ne;
  const uint32_t cv = quads ? nv + nf + ne : nv + ne;
  const uint32_t ce = quads ? 2 * ne + nc : 2 * ne + 3 * nf;
  const uint32_t cf = quads ? nc : 4 * nf;

  out.clear();
  MeshAccess::allocate_edges(out, ce);
  Writer w{MeshAccess::onext(out).data(), MeshAccess::org(out).data(), nullptr, nullptr};
  auto& vedge = MeshAccess::vertex_edge(out);
  auto& fedge = MeshAccess::face_edge(out);
  big_assign(out.position, cv, glm::dvec3(0.0));
  big_assign(vedge, cv, qe::kNone);
  big_assign(fedge, cf, qe::kNone);
  big_assign(out.face_hole, cf, uint8_t(0));
  big_assign(out.face_surface, cf, int32_t(-1));
  w.vedge = vedge.data();
  w.fedge = fedge.data();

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

  if (quads) {
    for (uint32_t f = 0; f < nf; ++f) {
      const uint32_t b = p.face_begin[f], n = p.face_size(f);
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t k = b + i, kp = b + (i + n - 1) % n;
        const uint32_t v = p.face_verts[k], e = p.face_edges[k], ep = p.face_edges[kp];
        // v -> edge point of e -> face point -> edge point of ep -> v.
        w.face<4>(k, {v, E0 + e, F0 + f, E0 + ep},
                  {qe::primal(half_at(p, e, v)), qe::primal(I0 + k), qe::sym(qe::primal(I0 + kp)),
                   qe::sym(qe::primal(half_at(p, ep, v)))});
      }
    }
  } else {
    for (uint32_t f = 0; f < nf; ++f) {
      const uint32_t b = p.face_begin[f];
      const uint32_t v[3] = {p.face_verts[b], p.face_verts[b + 1], p.face_verts[b + 2]};
      const uint32_t e[3] = {p.face_edges[b], p.face_edges[b + 1], p.face_edges[b + 2]};
      const uint32_t i0 = I0 + 3 * f;  // interior edge i0 + k joins the edge points of e[k] and e[k-1]
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t kp = (k + 2) % 3;
        w.face<3>(4 * f + k, {v[k], E0 + e[k], E0 + e[kp]},
                  {qe::primal(half_at(p, e[k], v[k])), qe::primal(i0 + k), qe::sym(qe::primal(half_at(p, e[kp], v[k])))});
      }
      w.face<3>(4 * f + 3, {E0 + e[0], E0 + e[1], E0 + e[2]},
                {qe::sym(qe::primal(i0 + 1)), qe::sym(qe::primal(i0 + 2)), qe::sym(qe::primal(i0))});
    }
  }

  // Boundary: the reverse of the in-edge leaves v with the hole on its left; across the
  // hole, counter-clockwise, comes the out-edge (as level_to_mesh.cpp).
  auto& onext = MeshAccess::onext(out);
  auto& org = MeshAccess::org(out);
  for (uint32_t v = 0; v < bout.size(); ++v) {
    if (bout[v] == kNoIndex) continue;
    const uint32_t c = bout[v], f = p.edge_faces[2 * p.face_edges[c]], cn = next_corner(c, f);
    const uint32_t cin = bin[v], fin = p.edge_faces[2 * p.face_edges[cin]];
    const QEdge in_rev = qe::sym(q_last(next_corner(cin, fin), fin));  // the parent vertex
    org[in_rev] = v;
    onext[in_rev] = q_first(c);
    const QEdge mid_rev = qe::sym(q_first(c));  // the edge point of the boundary edge leaving v
    org[mid_rev] = E0 + p.face_edges[c];
    onext[mid_rev] = q_last(cn, f);
  }
  MeshAccess::derive_dual_onext(out);

  out.vertex_corner.assign(cv, 0);
  out.vertex_sharpness.assign(cv, 0.0f);
  for (uint32_t v = 0; v < nv; ++v) {
    out.vertex_corner[v] = p.vertex_corner[v];
    out.vertex_sharpness[v] = decay(p.vertex_sharpness[v]);
  }
  for (uint32_t e = 0; e < ne; ++e)
    if (!p.is_boundary_edge(e)) out.edge_sharpness[2 * e] = out.edge_sharpness[2 * e + 1] = decay(p.edge_sharpness[e]);

  for (uint32_t v = 0; v < bout.size(); ++v) {  // one hole per boundary loop
    if (bout[v] == kNoIndex) continue;
    const QEdge s = qe::sym(q_first(bout[v]));
    if (org[qe::invrot(s)] != qe::kNone) continue;
    const qe::Index hole = out.add_face(true);
    QEdge e = s;
    do {
      org[qe::invrot(e)] = hole;
      e = out.lnext(e);
    } while (e != s);
    fedge[hole] = s;
  }
  return true;
}

}  // namespace slv::nodes::subdiv
