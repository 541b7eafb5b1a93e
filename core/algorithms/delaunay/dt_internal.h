// Shared pieces of the Delaunay algorithms (not a public header).
#pragma once

#include <cstdint>
#include <ctime>
#include <vector>

#include <glm/vec2.hpp>

#include "geom/predicates_inline.h"
#include "algorithms/delaunay/delaunay.h"
#include "quadedge/big_arrays.h"
#include "quadedge/mesh.h"
#include "util/parallel.h"

namespace slv::algo::dt {

using qe::kNone;
using qe::QEdge;

// Large arrays on transparent huge pages (quadedge/big_arrays.h): the first touch of
// fresh 4 KB pages costs more than the work done in them on this kind of machine.
using qe::big_resize;

// From this many points on, work that splits in two independent parts is given to two
// threads (when util::second_thread_allowed()): divide and conquer's two top-level
// halves, the output's vertices beside the sort, the output's edges beside its faces.
// Below it a thread's start is a noticeable part of the build (measured:
// docs/bench/hull-delaunay.md).
constexpr size_t kTwoThreadPoints = size_t(1) << 13;

// The calling thread's CPU time spent in f().
template <class F>
double thread_cpu_seconds(F&& f) {
  timespec t0{}, t1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  f();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  return double(t1.tv_sec - t0.tv_sec) + 1e-9 * double(t1.tv_nsec - t0.tv_nsec);
}

// Runs first() here and second() in a second thread, or both here one after the other
// when `two` is false; counts the second thread's excess (DelaunayStats).
template <class F, class G>
void run_two(bool two, DelaunayStats& st, F&& first, G&& second) {
  if (!two) {
    first();
    second();
    return;
  }
  double a = 0, b = 0;
  util::run_both([&] { a = thread_cpu_seconds(first); }, [&] { b = thread_cpu_seconds(second); });
  st.second_thread_excess_seconds += b > a ? b - a : 0.0;
}

// Predicates over vertex ids of one point array, at one accuracy.
template <geom::Accuracy A>
struct Geo {
  const glm::dvec2* p;
  // (A repeated vertex is answered 0 by the predicates themselves, without the exact
  // fallback, for every caller: geom/predicates_inline.h.)
  int orient(uint32_t a, uint32_t b, uint32_t c) const { return geom::orient2d_t<A>(p[a], p[b], p[c]); }
  bool ccw(uint32_t a, uint32_t b, uint32_t c) const { return orient(a, b, c) > 0; }
  template <class M>
  bool rightof(uint32_t x, const M& m, QEdge e) const { return ccw(x, m.dest(e), m.org(e)); }
  template <class M>
  bool leftof(uint32_t x, const M& m, QEdge e) const { return ccw(x, m.org(e), m.dest(e)); }
  // d strictly inside the circle through a, b, c (counter-clockwise).
  bool incircle(uint32_t a, uint32_t b, uint32_t c, uint32_t d) const {
    return geom::incircle_t<A>(p[a], p[b], p[c], p[d]) > 0;
  }
};

// A run of one algorithm: the input, its distinct points and the diagnostics.
struct Job {
  const std::vector<glm::dvec2>* pts = nullptr;
  std::vector<uint32_t> distinct;  // input ids of the distinct points (first copies),
                                   // sorted lexicographically (x, then y)
  std::vector<glm::dvec2> sorted;  // their coordinates in that order, contiguous
  std::vector<uint8_t> on_hull;    // per input id: a distinct point on the hull boundary
  size_t hull_count = 0;           // (collinear boundary points included)
  bool randomize = false;
  DelaunayResult* res = nullptr;
  void inconsistent(const std::string& what);
};

// The left face of e is a real (counter-clockwise) triangle, not the outer face.
// M: qe::Mesh or FlatMesh (dt_flat_mesh.h), which share these operator names.
template <class M, geom::Accuracy A>
inline bool left_is_triangle(const M& m, const Geo<A>& g, QEdge e) {
  const QEdge e1 = m.lnext(e), e2 = m.lnext(e1);
  if (m.lnext(e2) != e) return false;
  return g.ccw(m.org(e), m.dest(e), m.dest(e1));
}

// Lawson flips from a stack of suspect edges until every edge is locally Delaunay.
// Returns false when the cap was hit (only with inconsistent naive signs).
template <class M, geom::Accuracy A>
bool lawson_flips(M& m, const Geo<A>& g, std::vector<QEdge>& stack, size_t cap,
                  size_t& flips) {
  while (!stack.empty()) {
    const QEdge e = stack.back();
    stack.pop_back();
    if (!m.edge_alive(qe::edge_of(e))) continue;
    if (!left_is_triangle(m, g, e) || !left_is_triangle(m, g, qe::sym(e))) continue;
    const uint32_t a = m.org(e), b = m.dest(e);
    const uint32_t c = m.dest(m.lnext(e)), d = m.dest(m.lnext(qe::sym(e)));
    if (!g.incircle(a, b, c, d)) continue;
    if (flips >= cap) return false;
    const QEdge o1 = m.lnext(e), o2 = m.lprev(e), o3 = m.lnext(qe::sym(e)),
                o4 = m.lprev(qe::sym(e));
    m.swap(e);
    ++flips;
    stack.push_back(o1);
    stack.push_back(o2);
    stack.push_back(o3);
    stack.push_back(o4);
  }
  return true;
}

// Faces for a finished triangulation: counter-clockwise triangles are facets, every
// other Lnext orbit (the outer boundary, collinear chains) is a hole.
template <geom::Accuracy A>
void make_faces(qe::Mesh& m, const Geo<A>& g) {
  m.rebuild_faces([&](QEdge e) { return !left_is_triangle(m, g, e); });
}

// Sorted (lexicographic) distinct points; fills res.representative.
void dedupe(const std::vector<glm::dvec2>& pts, Job& job);
// Marks the distinct points on the convex hull boundary (Andrew's monotone chain,
// collinear boundary points kept). Needs at least 3 non-collinear points.
template <geom::Accuracy A> void mark_hull(Job& job);
// True when all distinct points are collinear (exactly); then `chain` is them sorted
// along the line.
bool all_collinear(const std::vector<glm::dvec2>& pts, const std::vector<uint32_t>& ids,
                   std::vector<uint32_t>& chain);
// Writes a finished scratch triangulation W (FlatMesh) into `out`, local vertex v
// becoming vmap[v]: its edges, and its faces with the facets told from the holes.
// With exact signs the result is a triangulation, whose only 3-cycle that is not one
// of its ccw triangles is the outer face of a 3-vertex hull: with a larger hull no
// orientation test is made (and no point prefetched for one).
template <geom::Accuracy A, class W>
void write_triangulation(W& w, qe::Mesh& out, const std::vector<uint32_t>& vmap,
                         const std::vector<glm::dvec2>& local, Job& job) {
  const Geo<A> g{local.data()};
  const bool trusted = A != geom::Accuracy::FloatNaive && job.hull_count > 3;
  const bool two = util::use_two_threads(local.size(), kTwoThreadPoints);
  w.write_to(out, vmap,
             [&](uint32_t a, uint32_t b, uint32_t c) { return trusted || g.ccw(a, b, c); },
             [&](auto&& first, auto&& second) { run_two(two, job.res->stats, first, second); },
             trusted ? nullptr : local.data(), sizeof(glm::dvec2));
}

// Edges between consecutive chain points (no faces yet); returns the first (out of
// chain[0]), or kNone for fewer than two points.
template <class M>
QEdge build_chain(const std::vector<uint32_t>& chain, M& m) {
  QEdge prev = kNone, first = kNone;
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    const QEdge e = m.make_edge();
    m.set_org(e, chain[i]);
    m.set_dest(e, chain[i + 1]);
    if (prev != kNone) m.splice(qe::sym(prev), e);
    else first = e;
    prev = e;
  }
  return first;
}

// The algorithms. Each writes the edges into `out` (which holds the input points as
// vertices); the caller makes the faces.
template <geom::Accuracy A> void divide_and_conquer(Job& job, qe::Mesh& out, bool alternating);
template <geom::Accuracy A> void incremental(Job& job, qe::Mesh& out, bool bounded, bool naive_locate);
template <geom::Accuracy A> void lifted_hull(Job& job, qe::Mesh& out);

// Insertion orders.
// Biased randomized insertion order of the distinct points (job.sorted, job.distinct):
// order = input ids, local = their coordinates, in insertion order.
void brio_order(const Job& job, uint64_t seed, std::vector<uint32_t>& order,
                std::vector<glm::dvec2>& local);

}  // namespace slv::algo::dt
