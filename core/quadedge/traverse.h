// Iteration over a qe::Mesh: orbits as ranges, and the usual element loops.
//   for (QEdge e : onext_orbit(m, m.vertex_edge(v)))  // edges leaving v, counterclockwise
//   for (QEdge e : lnext_orbit(m, m.face_edge(f)))    // edges of face f, counterclockwise
//   for_each_live_edge(m, [&](Index ed) { ... });
#pragma once

#include <vector>

#include "quadedge/mesh.h"

namespace slv::qe {

// An orbit of a quarter-edge under Onext or Lnext, as a forward range. An orbit
// started at kNone is empty.
template <bool kLnext>
class Orbit {
 public:
  Orbit(const Mesh& m, QEdge start) : m_(&m), start_(start) {}
  class iterator {
   public:
    iterator(const Mesh* m, QEdge start, QEdge cur) : m_(m), start_(start), cur_(cur) {}
    QEdge operator*() const { return cur_; }
    iterator& operator++() {
      cur_ = kLnext ? m_->lnext(cur_) : m_->onext(cur_);
      if (cur_ == start_) cur_ = kNone;
      return *this;
    }
    bool operator!=(const iterator& o) const { return cur_ != o.cur_; }
    bool operator==(const iterator& o) const { return cur_ == o.cur_; }

   private:
    const Mesh* m_;
    QEdge start_, cur_;
  };
  iterator begin() const { return {m_, start_, start_}; }
  iterator end() const { return {m_, start_, kNone}; }

 private:
  const Mesh* m_;
  QEdge start_;
};

inline Orbit<false> onext_orbit(const Mesh& m, QEdge e) { return {m, e}; }
inline Orbit<true> lnext_orbit(const Mesh& m, QEdge e) { return {m, e}; }

template <class F>
void for_each_live_edge(const Mesh& m, F&& f) {
  const size_t n = m.edge_capacity();
  for (Index ed = 0; ed < n; ++ed)
    if (m.edge_alive(ed)) f(ed);
}

template <class F>
void for_each_facet(const Mesh& m, F&& f) {
  const size_t n = m.face_count();
  for (Index fa = 0; fa < n; ++fa)
    if (!m.is_hole(fa) && m.face_edge(fa) != kNone) f(fa);
}

// Number of edges around a vertex (0 for an isolated one) and around a face.
inline size_t valence(const Mesh& m, Index v) {
  size_t n = 0;
  for (QEdge e : onext_orbit(m, m.vertex_edge(v))) { (void)e; ++n; }
  return n;
}
inline size_t face_degree(const Mesh& m, Index f) {
  size_t n = 0;
  for (QEdge e : lnext_orbit(m, m.face_edge(f))) { (void)e; ++n; }
  return n;
}

// True when a hole face touches the vertex.
inline bool is_boundary_vertex(const Mesh& m, Index v) {
  for (QEdge e : onext_orbit(m, m.vertex_edge(v)))
    if (m.left(e) != kNone && m.is_hole(m.left(e))) return true;
  return false;
}

// The quarter-edge from v0 to v1, or kNone. O(valence of v0).
inline QEdge find_edge(const Mesh& m, Index v0, Index v1) {
  if (v0 >= m.vertex_count() || v1 >= m.vertex_count()) return kNone;
  for (QEdge e : onext_orbit(m, m.vertex_edge(v0)))
    if (m.dest(e) == v1) return e;
  return kNone;
}

// Every hole face as its loop of quarter-edges (each with the hole on its left), in
// face order.
inline std::vector<std::vector<QEdge>> boundary_loops(const Mesh& m) {
  std::vector<std::vector<QEdge>> loops;
  for (Index f = 0; f < m.face_count(); ++f) {
    if (!m.is_hole(f) || m.face_edge(f) == kNone) continue;
    auto& loop = loops.emplace_back();
    for (QEdge e : lnext_orbit(m, m.face_edge(f))) loop.push_back(e);
  }
  return loops;
}

}  // namespace slv::qe
