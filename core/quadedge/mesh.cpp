// The Guibas-Stolfi operators on the index encoding of mesh.h.
#include "quadedge/mesh.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace slv::qe {


Index Mesh::add_vertex(const glm::dvec3& p) {
  // vertex_edge_ is one per vertex; a caller that grew `position` directly must have
  // sized the vertex arrays (MeshAccess::size_vertices) before adding more this way.
  assert(vertex_edge_.size() == position.size() && "vertex arrays out of step with position");
  const Index v = static_cast<Index>(position.size());
  position.push_back(p);
  vertex_edge_.push_back(kNone);
  vertex_corner.resize(position.size(), 0);
  vertex_sharpness.resize(position.size(), 0.0f);
  if (!normal.empty()) normal.resize(position.size(), glm::dvec3(0.0));
  if (!texcoord.empty()) texcoord.resize(position.size(), glm::dvec3(0.0));
  return v;
}

Index Mesh::add_face(bool hole) {
  assert(face_edge_.size() == face_hole.size() && face_surface.size() == face_hole.size() &&
         "face arrays out of step with face_hole");
  const Index f = static_cast<Index>(face_hole.size());
  face_hole.push_back(hole ? 1 : 0);
  face_surface.push_back(-1);
  face_edge_.push_back(kNone);
  return f;
}

void Mesh::reserve(size_t vertices, size_t edges, size_t faces) {
  position.reserve(vertices);
  vertex_edge_.reserve(vertices);
  vertex_corner.reserve(vertices);
  vertex_sharpness.reserve(vertices);
  onext_.reserve(4 * edges);
  org_.reserve(4 * edges);
  edge_sharpness.reserve(edges);
  face_hole.reserve(faces);
  face_surface.reserve(faces);
  face_edge_.reserve(faces);
}

void Mesh::clear() {
  position.clear();
  normal.clear();
  sector_normal.clear();
  texcoord.clear();
  corner_texcoord.clear();
  vertex_corner.clear();
  vertex_sharpness.clear();
  edge_sharpness.clear();
  face_surface.clear();
  face_hole.clear();
  onext_.clear();
  org_.clear();
  free_edges_.clear();
  vertex_edge_.clear();
  face_edge_.clear();
  live_edges_ = 0;
}

size_t Mesh::facet_count() const {
  size_t n = 0;
  for (uint8_t h : face_hole) n += h == 0;
  return n;
}

size_t Mesh::edge_count() const { return live_edges_; }

bool Mesh::is_boundary_edge(Index edge) const {
  const QEdge e = primal(edge);
  const Index l = left(e), r = right(e);
  return (l != kNone && is_hole(l)) || (r != kNone && is_hole(r));
}

// MakeEdge: e[0].next = e[0], e[1].next = e[3], e[2].next = e[2], e[3].next = e[1]:
// an edge that is not a loop, on a sphere with one face.
QEdge Mesh::make_edge() {
  // edge_sharpness is one per record: indexed below when a record is reused, and the
  // push_back of a new record keeps it so only if it held before.
  assert(edge_sharpness.size() == edge_capacity() && "edge_sharpness is not one per edge record");
  Index ed;
  if (!free_edges_.empty()) {
    ed = free_edges_.back();
    free_edges_.pop_back();
    assert(ed < edge_capacity() && !edge_alive(ed) && "free list names a live or missing record");
  } else {
    ed = static_cast<Index>(onext_.size() / 4);
    edge_sharpness.push_back(0.0f);
    onext_.resize(onext_.size() + 4);
    org_.resize(org_.size() + 4);
  }
  const QEdge e = primal(ed);
  onext_[e + 0] = e + 0;
  onext_[e + 1] = e + 3;
  onext_[e + 2] = e + 2;
  onext_[e + 3] = e + 1;
  for (int r = 0; r < 4; ++r) org_[e + r] = kNone;
  edge_sharpness[ed] = 0.0f;
  ++live_edges_;
  return e;
}

// Splice exchanges a.Onext with b.Onext and alpha.Onext with beta.Onext, where
// alpha = a.Onext.Rot and beta = b.Onext.Rot (Guibas-Stolfi section 6.2).
void Mesh::splice(QEdge a, QEdge b) {
  assert(live_quarter(a) && live_quarter(b) && "splice of a quarter-edge out of range or freed");
  // Both primal (joining/splitting vertex rings) or both dual (face rings): mixing the
  // kinds would put a face's quarter-edge into a vertex's Onext ring.
  assert(is_primal(a) == is_primal(b) && "splice of a primal with a dual quarter-edge");
  assert(live_quarter(onext_[a]) && live_quarter(onext_[b]) && "splice: Onext leaves the live records");
  const QEdge alpha = rot(onext_[a]);
  const QEdge beta = rot(onext_[b]);
  std::swap(onext_[a], onext_[b]);
  std::swap(onext_[alpha], onext_[beta]);
}

QEdge Mesh::connect(QEdge a, QEdge b) {
  assert(live_quarter(a) && live_quarter(b) && "connect of a quarter-edge out of range or freed");
  assert(is_primal(a) && is_primal(b) && "connect joins vertices: both arguments primal");
  // The new edge splits left(a), so b must be on that face too (Guibas-Stolfi: the
  // result is a subdivision only then). Walking the face is not cheap; its labels,
  // when the caller keeps them, are: they must agree.
  assert(left(a) == left(b) && "connect of two quarter-edges on different faces");
  const QEdge e = make_edge();
  splice(e, lnext(a));
  splice(sym(e), b);
  set_org(e, dest(a));
  set_dest(e, org(b));
  // The new edge lies inside left(a) (the face it splits); both sides carry that face
  // until the caller gives the cut-off part a face of its own.
  const Index f = left(a);
  if (f != kNone) {
    org_[invrot(e)] = f;
    org_[rot(e)] = f;
  }
  return e;
}

// A quarter-edge of e's orbit (Onext for primal e, giving vertices; via Lnext for
// faces) that can stand for the same element once e is gone, or kNone.
static QEdge other_in_orbit(const Mesh& m, QEdge e) {
  for (QEdge q = m.onext(e); q != e; q = m.onext(q))
    if (edge_of(q) != edge_of(e)) return q;
  return kNone;
}

void Mesh::set_org(QEdge e, Index v) {
  assert(live_quarter(e) && "set_org of a quarter-edge out of range or freed");
  // vertex_edge_ holds primal quarter-edges; the origin of a dual one is a face.
  assert(is_primal(e) && "set_org/set_dest of a dual quarter-edge (a face: use set_left)");
  assert((v == kNone || v < vertex_edge_.size()) && "set_org to a vertex that does not exist");
  const Index old = org_[e];
  org_[e] = v;
  if (old != kNone && old != v && old < vertex_edge_.size() && vertex_edge_[old] == e) {
    QEdge repl = kNone;
    for (QEdge q = onext_[e]; q != e; q = onext_[q])
      if (org_[q] == old) { repl = q; break; }
    vertex_edge_[old] = repl;
  }
  if (v != kNone && v < vertex_edge_.size()) vertex_edge_[v] = e;
}

void Mesh::set_left(QEdge e, Index f) {
  assert(live_quarter(e) && "set_left of a quarter-edge out of range or freed");
  // face_edge_ holds primal quarter-edges (an edge with the face on its left).
  assert(is_primal(e) && "set_left/set_right of a dual quarter-edge");
  assert((f == kNone || f < face_edge_.size()) && "set_left to a face that does not exist");
  const QEdge d = invrot(e);
  const Index old = org_[d];
  org_[d] = f;
  if (old != kNone && old != f && old < face_edge_.size() && face_edge_[old] == e) {
    QEdge repl = kNone;
    for (QEdge q = lnext(e); q != e; q = lnext(q))
      if (left(q) == old) { repl = q; break; }
    face_edge_[old] = repl;
  }
  if (f != kNone && f < face_edge_.size()) face_edge_[f] = e;
}

void Mesh::delete_edge(QEdge e) {
  const Index ed = edge_of(e);
  if (ed >= edge_capacity() || !edge_alive(ed)) return;  // documented: harmless
  assert(edge_sharpness.size() == edge_capacity() && "edge_sharpness is not one per edge record");
  const QEdge base = primal(ed);
  // Vertex and face representatives that point at this record move to a neighbour.
  for (QEdge q : {base, sym(base)}) {
    const Index v = org_[q];
    assert((v == kNone || v < vertex_edge_.size()) && "delete_edge: origin is not a vertex");
    if (v != kNone && vertex_edge_[v] == q) vertex_edge_[v] = other_in_orbit(*this, q);
    const Index f = org_[invrot(q)];
    assert((f == kNone || f < face_edge_.size()) && "delete_edge: left face is not a face");
    if (f != kNone && face_edge_[f] == q) {
      QEdge repl = kNone;
      for (QEdge p = lnext(q); p != q; p = lnext(p))
        if (edge_of(p) != ed) { repl = p; break; }
      face_edge_[f] = repl;
    }
  }
  splice(base, oprev(base));
  splice(sym(base), oprev(sym(base)));
  for (int r = 0; r < 4; ++r) {
    org_[base + r] = kNone;
    onext_[base + r] = kNone;  // marks the record free (edge_alive)
  }
  edge_sharpness[ed] = 0.0f;
  free_edges_.push_back(ed);
  --live_edges_;
}

void Mesh::swap(QEdge e) {
  assert(live_quarter(e) && is_primal(e) && "swap of a freed, missing or dual quarter-edge");
  // The diagonal of a quadrilateral: a triangle on each side, and two different ones
  // (an edge with the same face on both sides has no quadrilateral to turn in).
  assert(lnext(lnext(lnext(e))) == e && lnext(lnext(lnext(sym(e)))) == sym(e) &&
         "swap of an edge that is not between two triangles");
  assert(lnext(e) != sym(e) && lnext(lnext(e)) != sym(e) &&
         "swap of an edge with the same triangle on both sides");
  const QEdge a = oprev(e);
  const QEdge b = oprev(sym(e));
  const Index fl = left(e), fr = right(e);
  assert((fl == kNone || fl < face_edge_.size()) && (fr == kNone || fr < face_edge_.size()) &&
         "swap: a side of e is not a face");
  // The old endpoints stop being represented by e.
  for (QEdge q : {e, sym(e)}) {
    const Index v = org_[q];
    assert((v == kNone || v < vertex_edge_.size()) && "swap: origin is not a vertex");
    if (v != kNone && vertex_edge_[v] == q) vertex_edge_[v] = other_in_orbit(*this, q);
  }
  splice(e, a);
  splice(sym(e), b);
  splice(e, lnext(a));
  splice(sym(e), lnext(b));
  set_org(e, dest(a));
  set_dest(e, dest(b));
  // Re-label the two new triangles so every face is one Lnext orbit again.
  if (fl != kNone) {
    QEdge q = e;
    do { org_[invrot(q)] = fl; q = lnext(q); } while (q != e);
    face_edge_[fl] = e;
  }
  if (fr != kNone) {
    QEdge q = sym(e);
    do { org_[invrot(q)] = fr; q = lnext(q); } while (q != sym(e));
    face_edge_[fr] = sym(e);
  }
}

void Mesh::compact_edges() {
  const size_t n = edge_capacity();
  if (live_edges_ == n) return;
  assert(edge_sharpness.size() == n && "edge_sharpness is not one per edge record");
  std::vector<Index> remap(n, kNone);
  Index next = 0;
  for (Index ed = 0; ed < n; ++ed)
    if (edge_alive(ed)) remap[ed] = next++;
  auto map_q = [&](QEdge q) { return q == kNone ? kNone : (remap[edge_of(q)] << 2) | (q & 3u); };
  for (Index ed = 0; ed < n; ++ed) {
    const Index to = remap[ed];
    if (to == kNone) continue;
    for (int r = 0; r < 4; ++r) {
      onext_[4 * to + r] = map_q(onext_[4 * ed + r]);
      org_[4 * to + r] = org_[4 * ed + r];
    }
    edge_sharpness[to] = edge_sharpness[ed];
  }
  onext_.resize(4 * size_t(next));
  org_.resize(4 * size_t(next));
  edge_sharpness.resize(next);
  free_edges_.clear();
  for (QEdge& q : vertex_edge_) q = map_q(q);
  for (QEdge& q : face_edge_) q = map_q(q);
  for (auto& s : sector_normal) s.first = map_q(s.first);  // (the renumbering keeps their order)
  for (auto& c : corner_texcoord) c.first = map_q(c.first);
}

namespace {
bool by_quarter_edge(const std::pair<QEdge, glm::dvec3>& a, const std::pair<QEdge, glm::dvec3>& b) {
  return a.first < b.first;
}
}  // namespace

const glm::dvec3* Mesh::sector_normal_at(QEdge e) const {
  const auto it = std::lower_bound(sector_normal.begin(), sector_normal.end(), std::pair{e, glm::dvec3(0.0)},
                                   by_quarter_edge);
  return it != sector_normal.end() && it->first == e ? &it->second : nullptr;
}

glm::dvec3 Mesh::texcoord_at(QEdge e) const {
  const auto it = std::lower_bound(corner_texcoord.begin(), corner_texcoord.end(), std::pair{e, glm::dvec3(0.0)},
                                   by_quarter_edge);
  if (it != corner_texcoord.end() && it->first == e) return it->second;
  const Index v = org(e);
  return v < texcoord.size() ? texcoord[v] : glm::dvec3(0.0);
}

void sort_sector_normals(std::vector<std::pair<QEdge, glm::dvec3>>& sectors) {
  std::sort(sectors.begin(), sectors.end(), by_quarter_edge);
}

void sort_corner_texcoords(std::vector<std::pair<QEdge, glm::dvec3>>& corners) {
  std::stable_sort(corners.begin(), corners.end(), by_quarter_edge);
}

}  // namespace slv::qe
