// The primal refiner: Catmull-Clark's quad split and the 1-to-4 triangle split, built
// directly from the parent arrays (every child edge and face has a fixed place, so
// no pairing or hashing), plus one table row per child vertex from the scheme.
#include <algorithm>
#include <array>

#include "algorithms/subdivision/crease.h"
#include "algorithms/subdivision/face_origin.h"
#include "algorithms/subdivision/primal_scheme.h"

namespace slv::algo::subdiv {

namespace {

// Sharpness and attributes common to both splits: vertex children inherit the decayed
// vertex sharpness and the corner flag, the halves of a parent edge its decayed
// sharpness, and new edges inside a face are smooth.
void inherit_attributes(const Level& p, Level& c, uint32_t interior_edges) {
  const uint32_t nv = p.vertex_count, ne = p.edge_count();
  big_resize(c.vertex_sharpness, c.vertex_count);
  big_resize(c.vertex_corner, c.vertex_count);
  for (uint32_t v = 0; v < nv; ++v) {
    c.vertex_sharpness[v] = decay(p.vertex_sharpness[v]);
    c.vertex_corner[v] = p.vertex_corner[v];
  }
  std::fill(c.vertex_sharpness.begin() + nv, c.vertex_sharpness.end(), 0.0f);
  std::fill(c.vertex_corner.begin() + nv, c.vertex_corner.end(), uint8_t(0));
  big_resize(c.edge_sharpness, 2 * size_t(ne) + interior_edges);
  for (uint32_t e = 0; e < ne; ++e) c.edge_sharpness[2 * e] = c.edge_sharpness[2 * e + 1] = decay(p.edge_sharpness[e]);
  std::fill(c.edge_sharpness.begin() + 2 * size_t(ne), c.edge_sharpness.end(), 0.0f);
}


void split_quads(const Level& p, Level& c) {
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t nc = static_cast<uint32_t>(p.face_verts.size());
  const uint32_t F0 = nv, E0 = nv + nf;
  c.vertex_count = nv + nf + ne;
  c.uniform_face_size = 4;
  c.corner_layout = Level::CornerLayout::QuadSplit;
  big_resize(c.face_begin, size_t(nc) + 1);
  for (uint32_t k = 0; k <= nc; ++k) c.face_begin[k] = 4 * k;
  big_resize(c.face_verts, 4 * size_t(nc));
  big_resize(c.face_edges, 4 * size_t(nc));
  big_resize(c.edge_verts, 2 * (2 * size_t(ne) + nc));
  // Every interior edge gets both faces below; the halves start without (a boundary
  // half keeps its second slot empty).
  big_resize(c.edge_faces, 2 * (2 * size_t(ne) + nc));
  for (uint32_t e = 0; e < ne; ++e) {
    c.edge_verts[4 * e + 0] = p.edge_verts[2 * e];
    c.edge_verts[4 * e + 1] = E0 + e;
    c.edge_verts[4 * e + 2] = p.edge_verts[2 * e + 1];
    c.edge_verts[4 * e + 3] = E0 + e;
    for (uint32_t i = 0; i < 4; ++i) c.edge_faces[4 * size_t(e) + i] = kNoIndex;
  }
  // Holes are inherited; a parent without any leaves the child's list empty (= none),
  // which spares a byte per child face on the common closed or open model.
  const bool holes = p.has_holes();
  if (holes) big_assign(c.face_hole, nc, uint8_t(0)); else c.face_hole.clear();
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t b = p.face_begin[f], n = p.face_size(f);
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t k = b + i, kp = b + (i + n - 1) % n;
      const uint32_t v = p.face_verts[k], e = p.face_edges[k], ep = p.face_edges[kp];
      uint32_t* fv = &c.face_verts[4 * size_t(k)];
      uint32_t* fe = &c.face_edges[4 * size_t(k)];
      fv[0] = v;
      fv[1] = E0 + e;
      fv[2] = F0 + f;
      fv[3] = E0 + ep;
      fe[0] = half_leaving(p, k);
      fe[1] = 2 * ne + k;
      fe[2] = 2 * ne + kp;
      fe[3] = half_entering(p, kp, v);
      c.edge_verts[2 * (2 * size_t(ne) + k)] = E0 + e;
      c.edge_verts[2 * (2 * size_t(ne) + k) + 1] = F0 + f;
      // Faces of the child edges, by place: interior edge k lies between child faces k
      // and the next corner's; a half of parent edge e is on the same side as f.
      c.edge_faces[2 * (2 * size_t(ne) + k)] = k;
      c.edge_faces[2 * (2 * size_t(ne) + kp) + 1] = k;
      c.edge_faces[2 * size_t(fe[0]) + (p.edge_faces[2 * e] == f ? 0 : 1)] = k;
      c.edge_faces[2 * size_t(fe[3]) + (p.edge_faces[2 * ep] == f ? 0 : 1)] = k;
      if (holes) c.face_hole[k] = p.face_hole[f];
    }
  }
  inherit_attributes(p, c, nc);
}

void split_triangles(const Level& p, Level& c) {
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t E0 = nv;
  c.vertex_count = nv + ne;
  c.uniform_face_size = 3;
  c.corner_layout = Level::CornerLayout::TriangleSplit;
  big_resize(c.face_begin, 4 * size_t(nf) + 1);
  for (uint32_t k = 0; k <= 4 * nf; ++k) c.face_begin[k] = 3 * k;
  big_resize(c.face_verts, 12 * size_t(nf));
  big_resize(c.face_edges, 12 * size_t(nf));
  big_resize(c.edge_verts, 2 * (2 * size_t(ne) + 3 * size_t(nf)));
  big_resize(c.edge_faces, 2 * (2 * size_t(ne) + 3 * size_t(nf)));
  for (uint32_t e = 0; e < ne; ++e) {
    c.edge_verts[4 * e + 0] = p.edge_verts[2 * e];
    c.edge_verts[4 * e + 1] = E0 + e;
    c.edge_verts[4 * e + 2] = p.edge_verts[2 * e + 1];
    c.edge_verts[4 * e + 3] = E0 + e;
    for (uint32_t i = 0; i < 4; ++i) c.edge_faces[4 * size_t(e) + i] = kNoIndex;  // as split_quads
  }
  const bool holes = p.has_holes();
  if (holes) big_assign(c.face_hole, 4 * size_t(nf), uint8_t(0)); else c.face_hole.clear();
  const uint32_t I0 = 2 * ne;  // interior edge (f, k) joins the edge points of corner k
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t b = p.face_begin[f];
    const uint32_t v[3] = {p.face_verts[b], p.face_verts[b + 1], p.face_verts[b + 2]};
    const uint32_t e[3] = {p.face_edges[b], p.face_edges[b + 1], p.face_edges[b + 2]};
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t kp = (k + 2) % 3;
      uint32_t* fv = &c.face_verts[3 * (4 * size_t(f) + k)];
      uint32_t* fe = &c.face_edges[3 * (4 * size_t(f) + k)];
      fv[0] = v[k];
      fv[1] = E0 + e[k];
      fv[2] = E0 + e[kp];
      fe[0] = half_leaving(p, b + k);
      fe[1] = I0 + 3 * f + k;
      fe[2] = half_entering(p, b + kp, v[k]);
      c.edge_verts[2 * (size_t(I0) + 3 * f + k)] = E0 + e[k];
      c.edge_verts[2 * (size_t(I0) + 3 * f + k) + 1] = E0 + e[kp];
      // Faces by place (as split_quads): the corner face walks the interior edge in its
      // direction, the middle face against it; a half of a parent edge is on f's side.
      c.edge_faces[2 * (size_t(I0) + 3 * f + k)] = 4 * f + k;
      c.edge_faces[2 * (size_t(I0) + 3 * f + k) + 1] = 4 * f + 3;
      c.edge_faces[2 * size_t(fe[0]) + (p.edge_faces[2 * e[k]] == f ? 0 : 1)] = 4 * f + k;
      c.edge_faces[2 * size_t(fe[2]) + (p.edge_faces[2 * e[kp]] == f ? 0 : 1)] = 4 * f + k;
    }
    uint32_t* fv = &c.face_verts[3 * (4 * size_t(f) + 3)];
    uint32_t* fe = &c.face_edges[3 * (4 * size_t(f) + 3)];
    fv[0] = E0 + e[0];
    fv[1] = E0 + e[1];
    fv[2] = E0 + e[2];
    fe[0] = I0 + 3 * f + 1;
    fe[1] = I0 + 3 * f + 2;
    fe[2] = I0 + 3 * f + 0;
    if (holes)
      for (uint32_t k = 0; k < 4; ++k) c.face_hole[4 * f + k] = p.face_hole[f];
  }
  inherit_attributes(p, c, 3 * nf);
}

// The vertex rows: the parent rule, and when a semi-sharp feature runs out this level,
// the blend w * parent rule + (1 - w) * child rule (OpenSubdiv's
// Scheme::ComputeVertexVertexMask).
class VertexRows {
 public:
  VertexRows(const Level& p, const PrimalScheme& s) : p_(p), s_(s) {}

  void write(uint32_t v, RowWriter& w) {
    if (s_.interpolating() || p_.vface_count(v) == 0) {
      w.add(v, 1.0);
      return;
    }
    if (any_sharp_ < 0) {
      // A level without any sharpness (the common smooth model, and every level after
      // the semi-sharp ones ran out) needs no rule per vertex. Looked at once, when the
      // first vertex off the fast path comes.
      any_sharp_ = 0;
      for (float x : p_.edge_sharpness) any_sharp_ |= x > 0.0f;
      for (float x : p_.vertex_sharpness) any_sharp_ |= x > 0.0f;
    }
    if (!any_sharp_) {
      s_.vertex_smooth(p_, v, w);
      return;
    }
    const uint32_t b = p_.vedge_begin[v], n = p_.valence(v);
    ps_.resize(n);
    cs_.resize(n);
    for (uint32_t i = 0; i < n; ++i) {
      ps_[i] = p_.edge_sharpness[p_.vedges[b + i]];
      cs_[i] = decay(ps_[i]);
    }
    const float pv = p_.vertex_sharpness[v], cv = decay(pv);
    const Rule pr = vertex_rule(pv, ps_.data(), int(n));
    if (pr == Rule::Smooth || pr == Rule::Dart) {
      s_.vertex_smooth(p_, v, w);
      return;
    }
    const Rule cr = vertex_rule(cv, cs_.data(), int(n));
    if (cr == pr) {
      emit(v, pr, ps_, w);
      return;
    }
    const double f = fractional_weight(pv, cv, ps_.data(), cs_.data(), int(n));
    if (f > 0.0) {
      w.set_scale(f);
      emit(v, pr, ps_, w);
    }
    if (f < 1.0) {
      w.set_scale(1.0 - f);
      emit(v, cr, cs_, w);
    }
  }

 private:
  void emit(uint32_t v, Rule r, const std::vector<float>& sharp, RowWriter& w) {
    if (r == Rule::Smooth || r == Rule::Dart) {
      s_.vertex_smooth(p_, v, w);
    } else if (r == Rule::Crease) {
      uint32_t ends[2] = {kNoIndex, kNoIndex}, m = 0;
      const uint32_t b = p_.vedge_begin[v];
      for (uint32_t i = 0; i < sharp.size() && m < 2; ++i)
        if (sharp[i] > 0.0f) ends[m++] = p_.vedges[b + i];
      s_.vertex_crease(p_, v, ends[0], ends[1], w);
    } else {
      w.add(v, 1.0);
    }
  }

  const Level& p_;
  const PrimalScheme& s_;
  std::vector<float> ps_, cs_;
  int any_sharp_ = -1;  // not looked at yet
};

// An edge of sharpness s: smooth if s = 0, the crease rule while s >= 1, and
// s * crease + (1 - s) * smooth when 0 < s < 1 (its last sharp level).
void write_edge_row(const Level& p, const PrimalScheme& s, uint32_t e, RowWriter& w) {
  const float sh = p.edge_sharpness[e];
  if (p.is_boundary_edge(e) || sh >= 1.0f) {
    s.edge_crease(p, e, w);
  } else if (sh <= 0.0f) {
    s.edge_smooth(p, e, w);
  } else {
    w.set_scale(sh);
    s.edge_crease(p, e, w);
    w.set_scale(1.0 - sh);
    s.edge_smooth(p, e, w);
  }
}

}  // namespace

namespace {

// The child's incidence by place, from the parent's: the same lists build_incidence
// would find (in another order), without its counting sort over the whole child.
// Parent vertex v keeps its valence (the halves of its edges) and its face count (the
// child faces at its corners); a face point has one interior edge and one child face
// per corner; an edge point has its two halves, then per side the interior edges and
// child faces that touch it.
void first_incident_edges(const Level& p, Split split, Level& c);
void child_incidence_lists(const Level& p, Split split, Level& c);

// lists = false: the offsets only, and of each list its first edge (see split_primal).
void child_incidence(const Level& p, Split split, Level& c, bool lists) {
  const bool quads = split == Split::Quad;
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t F0 = nv, E0 = quads ? nv + nf : nv, cv = c.vertex_count;
  big_resize(c.vedge_begin, size_t(cv) + 1);
  big_resize(c.vface_begin, size_t(cv) + 1);
  uint32_t* eb = c.vedge_begin.data();
  uint32_t* fb = c.vface_begin.data();
  for (uint32_t v = 0; v < nv; ++v) {
    eb[v] = p.vedge_begin[v];
    fb[v] = p.vface_begin[v];
  }
  uint32_t E = p.vedge_begin[nv], F = p.vface_begin[nv];
  if (quads)
    for (uint32_t f = 0; f < nf; ++f) {
      eb[F0 + f] = E;
      fb[F0 + f] = F;
      E += p.face_size(f);
      F += p.face_size(f);
    }
  for (uint32_t e = 0; e < ne; ++e) {
    const uint32_t sides = p.is_boundary_edge(e) ? 1 : 2;
    eb[E0 + e] = E;
    fb[E0 + e] = F;
    E += quads ? 2 + sides : 2 + 2 * sides;
    F += quads ? 2 * sides : 3 * sides;
  }
  eb[cv] = E;
  fb[cv] = F;
  big_resize(c.vedges, E);
  big_resize(c.vfaces, F);
  c.partial_incidence = !lists;
  if (!lists) {
    first_incident_edges(p, split, c);
    return;
  }
  child_incidence_lists(p, split, c);
}

// Each child vertex's first incident edge, as child_incidence_lists lists it (the mesh
// writer's vertex edge).
void first_incident_edges(const Level& p, Split split, Level& c) {
  const bool quads = split == Split::Quad;
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t F0 = nv, E0 = quads ? nv + nf : nv, I0 = 2 * ne;
  const uint32_t* eb = c.vedge_begin.data();
  uint32_t* ve = c.vedges.data();
  for (uint32_t v = 0; v < nv; ++v)
    if (p.vedge_begin[v] < p.vedge_begin[v + 1]) ve[eb[v]] = half_at(p, p.vedges[p.vedge_begin[v]], v);
  if (quads)
    for (uint32_t f = 0; f < nf; ++f) ve[eb[F0 + f]] = I0 + p.face_begin[f];
  for (uint32_t e = 0; e < ne; ++e) ve[eb[E0 + e]] = 2 * e;
}

// The lists of child_incidence (its offsets already in c).
void child_incidence_lists(const Level& p, Split split, Level& c) {
  const bool quads = split == Split::Quad;
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t F0 = nv, E0 = quads ? nv + nf : nv, I0 = 2 * ne;
  const uint32_t* eb = c.vedge_begin.data();
  const uint32_t* fb = c.vface_begin.data();
  uint32_t* ve = c.vedges.data();
  uint32_t* vf = c.vfaces.data();
  for (uint32_t v = 0; v < nv; ++v) {
    for (uint32_t k = p.vedge_begin[v]; k < p.vedge_begin[v + 1]; ++k) ve[k] = half_at(p, p.vedges[k], v);
    uint32_t prev_f = kNoIndex, corner = kNoIndex;
    for (uint32_t k = p.vface_begin[v]; k < p.vface_begin[v + 1]; ++k) {
      const uint32_t f = p.vfaces[k], b = p.face_begin[f];
      // A face listed twice (v at two of its corners) comes twice in a row.
      uint32_t i = f == prev_f ? corner + 1 : b;
      while (i < p.face_begin[f + 1] && p.face_verts[i] != v) ++i;
      corner = i;
      prev_f = f;
      vf[k] = quads ? i : 4 * f + (i - b);
    }
  }
  if (quads)
    for (uint32_t f = 0; f < nf; ++f)
      for (uint32_t b = p.face_begin[f], i = 0; i < p.face_size(f); ++i) {
        ve[eb[F0 + f] + i] = I0 + b + i;
        vf[fb[F0 + f] + i] = b + i;
      }
  for (uint32_t e = 0; e < ne; ++e) {
    uint32_t o = eb[E0 + e], q = fb[E0 + e];
    ve[o++] = 2 * e;
    ve[o++] = 2 * e + 1;
    uint32_t first = kNoIndex;
    for (uint32_t s = 0; s < (p.is_boundary_edge(e) ? 1u : 2u); ++s) {
      const uint32_t f = p.edge_faces[2 * e + s], b = p.face_begin[f];
      const uint32_t cc = p.corner_of_edge(f, e, s == 1 && f == p.edge_faces[2 * e] ? first : kNoIndex);
      first = cc;
      const uint32_t nx = cc + 1 == p.face_begin[f + 1] ? b : cc + 1;
      if (quads) {
        ve[o++] = I0 + cc;
        vf[q++] = cc;
        vf[q++] = nx;
      } else {
        ve[o++] = I0 + 3 * f + (cc - b);
        ve[o++] = I0 + 3 * f + (nx - b);
        vf[q++] = 4 * f + (cc - b);
        vf[q++] = 4 * f + (nx - b);
        vf[q++] = 4 * f + 3;
      }
    }
  }
}

}  // namespace

void split_primal(const Level& p, Split split, Level& c, bool incidence_lists) {
  if (split == Split::Quad) split_quads(p, c); else split_triangles(p, c);
  primal_child_origins(p, split, c.face_origin);
  if (p.vedge_begin.size() == size_t(p.vertex_count) + 1 && p.vface_begin.size() == size_t(p.vertex_count) + 1) {
    child_incidence(p, split, c, incidence_lists);
  } else {
    build_incidence(c);  // a parent without incidence (a test's level 0)
    c.partial_incidence = false;
  }
}

void complete_incidence(const Level& p, Split split, Level& c) {
  if (!c.partial_incidence) return;
  child_incidence_lists(p, split, c);
  c.partial_incidence = false;
}

uint32_t primal_child_vertices(const Level& p, Split split) {
  return p.vertex_count + (split == Split::Quad ? p.face_count() : 0) + p.edge_count();
}

namespace {
// Per row of each kind (regular case): terms, to size a table up front, and time, to
// balance two parts. The times are measured, in ns per row (writing + sweeping a row
// of the million-face level; docs/bench/subdivision.md): balancing by terms gave the
// first part too many rows, as a vertex row's ring gathers cost more per term, and the
// two-thread rebuild waited for it.
struct RowCosts {
  double vertex, face, edge;
};
RowCosts row_terms(Split split) { return split == Split::Quad ? RowCosts{9, 4, 6} : RowCosts{7, 0, 4}; }
RowCosts row_times(Split split) { return split == Split::Quad ? RowCosts{23, 6, 10} : RowCosts{26, 0, 15}; }
}  // namespace

uint32_t primal_middle_row(const Level& p, Split split) {
  const RowCosts c = row_times(split);
  const double nv = p.vertex_count, nf = split == Split::Quad ? p.face_count() : 0, ne = p.edge_count();
  double half = (c.vertex * nv + c.face * nf + c.edge * ne) / 2;
  if (half <= c.vertex * nv) return uint32_t(half / c.vertex);
  half -= c.vertex * nv;
  if (half <= c.face * nf) return uint32_t(nv + half / c.face);
  half -= c.face * nf;
  return uint32_t(nv + nf + half / c.edge);
}

void primal_rows(const Level& p, const PrimalScheme& s, StencilTable& t, uint32_t r0, uint32_t r1) {
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  const uint32_t F0 = nv, E0 = s.split() == Split::Quad ? nv + nf : nv, end = E0 + ne;
  r1 = std::min(r1, end);
  r0 = std::min(r0, r1);
  t.clear();
  const RowCosts c = row_terms(s.split());
  auto count = [&](uint32_t lo, uint32_t hi) { return hi > lo ? size_t(hi - lo) : size_t(0); };
  const size_t nvr = count(r0, std::min(r1, F0)), nfr = count(std::max(r0, F0), std::min(r1, E0)),
               ner = count(std::max(r0, E0), r1);
  t.presize_terms(size_t(c.vertex * nvr + c.face * nfr + c.edge * ner) + 64);
  qe::reserve_big(t.offsets, size_t(r1 - r0) + 1);
  qe::reserve_big(t.wstart, size_t(r1 - r0));
  RowWriter w(t);
  VertexRows vrows(p, s);
  // Runs of regular rows, each broken by one row through the general rules.
  for (uint32_t v = r0, end = std::min(r1, F0); v < end; ++v) {
    v = s.regular_vertices(p, v, end, w);
    if (v == end) break;
    vrows.write(v, w);
    w.end_row();
  }
  if (F0 < E0)  // face rows [F0, E0) (none for triangles)
    for (uint32_t f = std::max(r0, F0) - F0, end = std::max(std::min(r1, E0), F0) - F0; f < end; ++f) {
      f = s.regular_faces(p, f, end, w);
      if (f == end) break;
      s.face_point(p, f, w);
      w.end_row();
    }
  for (uint32_t e = std::max(r0, E0) - E0, end = std::max(r1, E0) - E0; e < end; ++e) {  // edge rows [E0, end)
    e = s.regular_edges(p, e, end, w);
    if (e == end) break;
    write_edge_row(p, s, e, w);
    w.end_row();
  }
}

void primal_points(const Level& p, const PrimalScheme& s, const glm::dvec3* src, glm::dvec3* dst, StencilTable& t) {
  std::vector<uint32_t> others;
  s.evaluate_direct(p, src, dst, others);
  if (others.empty()) return;
  // The general rules for the child vertices left over (in any order: every row reads
  // only the level above), then their points.
  const uint32_t F0 = p.vertex_count, E0 = s.split() == Split::Quad ? F0 + p.face_count() : F0;
  t.clear();
  RowWriter w(t);
  VertexRows vrows(p, s);
  for (uint32_t r : others) {
    if (r < F0) vrows.write(r, w);
    else if (r < E0) s.face_point(p, r - F0, w);
    else write_edge_row(p, s, r - E0, w);
    w.end_row();
  }
  for (size_t i = 0; i < others.size(); ++i)
    dst[others[i]] = row_value(t.indices.data() + t.offsets[i], t.pool.data() + t.wstart[i],
                               t.offsets[i + 1] - t.offsets[i], src);
}

void refine_primal(const Level& p, const PrimalScheme& s, Level& c, StencilTable& t) {
  split_primal(p, s.split(), c);
  primal_rows(p, s, t);
}

void crease_midpoint(const Level& p, uint32_t e, RowWriter& w) {
  w.add(p.edge_verts[2 * e], 0.5);
  w.add(p.edge_verts[2 * e + 1], 0.5);
}

void crease_vertex_cubic(const Level& p, uint32_t v, uint32_t e0, uint32_t e1, RowWriter& w) {
  w.add(v, 0.75);
  w.add(p.other_vertex(e0, v), 0.125);
  w.add(p.other_vertex(e1, v), 0.125);
}

namespace {
// The crease neighbour beyond `a` on the sharp polygon through edge e, or kNoIndex
// when a is not a crease vertex (exactly two sharp edges, smooth vertex).
uint32_t crease_beyond(const Level& p, uint32_t e, uint32_t a) {
  if (p.vertex_sharpness[a] > 0.0f) return kNoIndex;
  uint32_t other = kNoIndex, sharp = 0;
  for (uint32_t k = p.vedge_begin[a]; k < p.vedge_begin[a + 1]; ++k) {
    const uint32_t f = p.vedges[k];
    if (p.edge_sharpness[f] > 0.0f || p.is_boundary_edge(f)) {
      ++sharp;
      if (f != e) other = p.other_vertex(f, a);
    }
  }
  return sharp == 2 ? other : kNoIndex;
}
}  // namespace

void crease_four_point(const Level& p, uint32_t e, RowWriter& w) {
  const uint32_t a = p.edge_verts[2 * e], b = p.edge_verts[2 * e + 1];
  const uint32_t a0 = crease_beyond(p, e, a), b0 = crease_beyond(p, e, b);
  w.add(a, 9.0 / 16.0);
  w.add(b, 9.0 / 16.0);
  // A missing end point is the reflection 2a - b: -1/16 (2a - b).
  if (a0 != kNoIndex) w.add(a0, -1.0 / 16.0); else { w.add(a, -2.0 / 16.0); w.add(b, 1.0 / 16.0); }
  if (b0 != kNoIndex) w.add(b0, -1.0 / 16.0); else { w.add(b, -2.0 / 16.0); w.add(a, 1.0 / 16.0); }
}

}  // namespace slv::algo::subdiv
