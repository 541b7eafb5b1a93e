// Divide and conquer Delaunay triangulation on the quad-edge structure.
//
// DivideAndConquer: Guibas and Stolfi, "Primitives for the manipulation of general
// subdivisions and the computation of Voronoi diagrams", ACM TOG 4(2) 1985, section
// 9: sort lexicographically, split in halves, merge the two triangulations bottom-up
// with the rising bubble. Only orient2d and incircle decide, so with exact signs the
// merge is exact, also on collinear and cocircular input.
//
// DivideAndConquerAlternating: Dwyer, "A faster divide-and-conquer algorithm for
// constructing Delaunay triangulations", Algorithmica 2 (1987): cut alternately by x
// and by y (a median split with nth_element at each level), so the halves stay
// roughly square and the merges touch fewer edges. A y-cut is the same merge seen in
// coordinates rotated by -90 degrees, (x, y) -> (y, -x): orientation and incircle are
// invariant under rotation, so the merge code is shared; only "leftmost/rightmost"
// change meaning, and the hull handles a child returns are re-found along the
// parent's axis by walking the child's convex hull.
//
// Both run on FlatMesh (dt_flat_mesh.h: half-edges in one pre-reserved array, primal
// rings only), written into the output mesh once at the end. The class is a template
// over the mesh type (qe::Mesh has the same operator names), but only FlatMesh is
// instantiated, so only that is compiled and tested.
#include <algorithm>

#include "algorithms/delaunay/dt_flat_mesh.h"
#include "algorithms/delaunay/dt_internal.h"
#include "util/parallel.h"
#include "util/progress.h"

namespace slv::algo::dt {
namespace {

struct Handles {
  QEdge le = kNone, re = kNone;  // ccw hull edge out of the minimum, cw hull edge out of the maximum
};

// Cache-line aligned for the same reason as FlatMesh: two of these run in two threads
// side by side, and the y-cuts write scratch_.
template <geom::Accuracy A, class M>
class alignas(64) DivideConquer {
 public:
  DivideConquer(const std::vector<glm::dvec2>& pts, M& m)
      : p_(pts), m_(m), g_{pts.data()}, cap_(4 * pts.size() + 64) {}

  bool broken = false;  // a cap was hit (contradictory naive signs)
  // Counts the points placed in base cases; only on the thread that watches progress.
  progress::Stage* stage = nullptr;
  size_t placed = 0;


  Handles plain(uint32_t* ids, size_t n) {
    if (n <= 3) return base(ids, n);
    const size_t h = n / 2;
    Handles l = plain(ids, h);
    Handles r = plain(ids + h, n - h);
    return merge(l, r);
  }

  // Dwyer's alternating cuts on quadtree cell boundaries: the points (and ids) are in
  // the Z order of their quantised coordinates (keys: x and y bits interleaved, x
  // above y), so every quadtree cell is a contiguous range and its halves along the
  // next key bit are split by a vertical (x bit) or horizontal (y bit) line. The
  // quantisation is monotone, so a smaller x (y) bit at the first differing level
  // means a strictly smaller x (y): the halves are separated as merge() needs.
  // Points sharing a whole key (closer than the quantum), and cells that would split
  // off a single point, fall back to median cuts.
  Handles zorder(uint32_t* ids, const uint64_t* keys, size_t n, int bit) {
    if (n <= 3) {
      std::sort(ids, ids + n, [&](uint32_t a, uint32_t b) { return less(0, a, b); });
      return base(ids, n);
    }
    const ZCut c = zcut(keys, n, bit);
    if (c.at == 0) {  // median cuts from here (they never leave a side of one point)
      std::sort(ids, ids + n, [&](uint32_t a, uint32_t b) { return less(0, a, b); });
      return alternating(ids, n, 0);
    }
    Handles l = zorder(ids, keys, c.at, c.bit - 1);
    Handles r = zorder(ids + c.at, keys + c.at, n - c.at, c.bit - 1);
    return merge_along(l, r, c.axis);
  }

  // The cut of a Z-order cell [0, n) (n > 3) at the first key bit from `bit` down that
  // splits it: `at` points below (0: none that leaves two points on each side), by a
  // line across `axis` (0: a vertical line, an x bit).
  struct ZCut {
    size_t at = 0;
    int bit = 0, axis = 0;
  };
  static ZCut zcut(const uint64_t* keys, size_t n, int bit) {
    for (; bit >= 0; --bit) {
      const uint64_t mask = uint64_t(1) << bit;
      const size_t s = size_t(std::partition_point(keys, keys + n,
                                                   [&](uint64_t k) { return !(k & mask); }) - keys);
      if (s == 0 || s == n) continue;  // the cell is empty on one side: no cut here
      if (s == 1 || s == n - 1) break;  // a lone point has no edge to merge by
      return {s, bit, (bit & 1) ? 0 : 1};
    }
    return {};
  }

  // Merges two triangulations separated by a vertical line, l the left one.
  Handles merge(Handles l, Handles r) { return merge(l.le, l.re, r.le, r.re); }
  // The same for a cut across `axis` (l below it), the handles being those of any axis.
  Handles merge_along(Handles l, Handles r, int axis) {
    l = rehandle_from(l, axis);
    r = rehandle_from(r, axis);
    return merge(l.le, l.re, r.le, r.re);
  }

  // ids[0, n) must be in lexicographic (x, y) order (true of 0..m-1, and kept below):
  // an x-cut is then a split at the middle index, and a y-cut selects the median in
  // (y, -x) order on a copy and partitions stably around it, so both halves stay in
  // x order for the x-cuts below them. One selection per two levels, none for x.
  Handles alternating(uint32_t* ids, size_t n, int axis) {
    if (n <= 3) {
      std::sort(ids, ids + n, [&](uint32_t a, uint32_t b) { return less(axis, a, b); });
      return base(ids, n);
    }
    const size_t h = n / 2;
    if (axis == 1) {
      scratch_.assign(ids, ids + n);
      std::nth_element(scratch_.begin(), scratch_.begin() + h, scratch_.end(),
                       [&](uint32_t a, uint32_t b) { return less(1, a, b); });
      const uint32_t med = scratch_[h];
      size_t lo = 0, hi = 0;
      for (size_t i = 0; i < n; ++i) {  // branch-free: the outcome is a coin toss
        const uint32_t id = ids[i];
        const bool left = less(1, id, med);
        ids[lo] = id;
        scratch_[hi] = id;
        lo += left;
        hi += !left;
      }
      std::copy(scratch_.begin(), scratch_.begin() + hi, ids + lo);
    }
    Handles l = alternating(ids, h, 1 - axis);
    Handles r = alternating(ids + h, n - h, 1 - axis);
    l = rehandle(l.le, axis);
    r = rehandle(r.le, axis);
    return merge(l.le, l.re, r.le, r.re);
  }

 private:
  // Lexicographic order along an axis: axis 0 = (x, y); axis 1 = rotated (y, -x).
  bool less(int axis, uint32_t a, uint32_t b) const {
    const glm::dvec2 &pa = p_[a], &pb = p_[b];
    if (axis == 0) return pa.x < pb.x || (pa.x == pb.x && pa.y < pb.y);
    return pa.y < pb.y || (pa.y == pb.y && pa.x > pb.x);
  }

  // The handles of `axis` from those of a child (of any axis): a linear order is
  // unimodal around a convex hull (collinear chains included), so walking from the
  // child's minimum (maximum) towards smaller (larger) values reaches the new one,
  // about a quarter of the hull away, where rehandle() walks all of it.
  // Counter-clockwise hull edges have the outer face on the right: the next one is
  // Rprev(e), the previous one Sym(Oprev(e)).
  Handles rehandle_from(Handles h, int axis) {
    auto extreme = [&](QEdge e, bool lowest) {  // ccw hull edge out of the extreme
      auto better = [&](uint32_t a, uint32_t b) { return lowest ? less(axis, a, b) : less(axis, b, a); };
      for (QEdge nx = m_.rprev(e); better(m_.org(nx), m_.org(e)); nx = m_.rprev(e)) e = nx;
      for (QEdge pv = qe::sym(m_.oprev(e)); better(m_.org(pv), m_.org(e)); pv = qe::sym(m_.oprev(e))) e = pv;
      return e;
    };
    const QEdge lo = extreme(h.le, true);
    const QEdge hi = extreme(m_.rprev(qe::sym(h.re)), false);
    return {lo, m_.oprev(hi)};
  }

  // Walks the hull (counter-clockwise hull edges have the outer face on the right;
  // the next one is Rprev) to the handles of the given axis.
  Handles rehandle(QEdge start, int axis) {
    QEdge e = start, lo = start, into_hi = start;
    do {
      if (less(axis, m_.org(e), m_.org(lo))) lo = e;
      if (less(axis, m_.dest(into_hi), m_.dest(e))) into_hi = e;
      e = m_.rprev(e);
    } while (e != start);
    return {lo, qe::sym(into_hi)};
  }

  Handles base(uint32_t* s, size_t n) {
    placed += n;
    if (stage) stage->advance(placed);
    if (n == 2) {
      const QEdge a = m_.make_edge();
      m_.set_org(a, s[0]);
      m_.set_dest(a, s[1]);
      return {a, qe::sym(a)};
    }
    const QEdge a = m_.make_edge(), b = m_.make_edge();
    m_.splice(qe::sym(a), b);
    m_.set_org(a, s[0]);
    m_.set_dest(a, s[1]);
    m_.set_org(b, s[1]);
    m_.set_dest(b, s[2]);
    const int o = g_.orient(s[0], s[1], s[2]);
    if (o > 0) {
      m_.connect(b, a);
      return {a, qe::sym(b)};
    }
    if (o < 0) {
      const QEdge c = m_.connect(b, a);
      return {qe::sym(c), c};
    }
    return {a, qe::sym(b)};  // collinear: a chain
  }

  bool valid(QEdge e, QEdge basel) const { return g_.rightof(m_.dest(e), m_, basel); }

  // A deletion the exact predicates can never ask for: the base edge or a handle the
  // caller keeps. Contradictory naive signs can (7 cocircular points did), and the
  // handle would then point at a freed record.
  bool forbidden(QEdge cand, QEdge basel, QEdge ldo, QEdge rdo, size_t& deletions) const {
    const QEdge rec = cand >> 2;
    return rec == (basel >> 2) || rec == (ldo >> 2) || rec == (rdo >> 2) || ++deletions > cap_;
  }

  Handles merge(QEdge ldo, QEdge ldi, QEdge rdi, QEdge rdo) {
    if (broken) return {ldo, rdo};  // contradictory signs met already: the caller starts over
    size_t deletions = 0;
    // The lower common tangent. With exact signs both loops below end after O(n)
    // steps; the caps only stop contradictory naive signs from cycling.
    for (size_t k = 0;; ++k) {
      if (k > cap_) { broken = true; break; }
      if (g_.leftof(m_.org(rdi), m_, ldi)) ldi = m_.lnext(ldi);
      else if (g_.rightof(m_.org(ldi), m_, rdi)) rdi = m_.rprev(rdi);
      else break;
    }
    QEdge basel = m_.connect(qe::sym(rdi), ldi);
    if (m_.org(ldi) == m_.org(ldo)) ldo = qe::sym(basel);
    if (m_.org(rdi) == m_.org(rdo)) rdo = basel;
    // The rising bubble: add cross edges bottom-up, deleting left and right edges that
    // fail the circle test against the current base.
    for (size_t k = 0;; ++k) {
      if (k > cap_) { broken = true; break; }
      // (A candidate's validity is tested again only when deletions changed it.)
      QEdge lcand = m_.onext(qe::sym(basel));
      bool lv = valid(lcand, basel);
      if (lv) {
        bool deleted = false;
        while (g_.incircle(m_.dest(basel), m_.org(basel), m_.dest(lcand),
                           m_.dest(m_.onext(lcand)))) {
          if (forbidden(lcand, basel, ldo, rdo, deletions)) {
            broken = true;
            return {ldo, rdo};
          }
          const QEdge t = m_.onext(lcand);
          m_.delete_edge(lcand);
          lcand = t;
          deleted = true;
        }
        if (deleted) lv = valid(lcand, basel);
      }
      QEdge rcand = m_.oprev(basel);
      bool rv = valid(rcand, basel);
      if (rv) {
        bool deleted = false;
        while (g_.incircle(m_.dest(basel), m_.org(basel), m_.dest(rcand),
                           m_.dest(m_.oprev(rcand)))) {
          if (forbidden(rcand, basel, ldo, rdo, deletions)) {
            broken = true;
            return {ldo, rdo};
          }
          const QEdge t = m_.oprev(rcand);
          m_.delete_edge(rcand);
          rcand = t;
          deleted = true;
        }
        if (deleted) rv = valid(rcand, basel);
      }
      if (!lv && !rv) break;
      if (!lv || (rv && g_.incircle(m_.dest(lcand), m_.org(lcand), m_.org(rcand),
                                    m_.dest(rcand))))
        basel = m_.connect(rcand, qe::sym(basel));
      else
        basel = m_.connect(qe::sym(basel), qe::sym(lcand));
    }
    return {ldo, rdo};
  }

  const std::vector<glm::dvec2>& p_;
  M& m_;
  Geo<A> g_;
  size_t cap_;
  std::vector<uint32_t> scratch_;  // the y-cut's selection and partition buffer
};

// 22 bits of each coordinate interleaved (x bits odd, y bits even): a 44-bit key.
constexpr int kZBits = 22;

// Records beyond 3 per point, for each range of a split.
constexpr size_t kEdgeMargin = 64;
// From this many points on, the two halves of the top-level cut are built apart (and
// by two threads when allowed; dt_internal.h).
constexpr size_t kSplitPoints = kTwoThreadPoints;
uint64_t spread_bits(uint32_t v) {  // bit i -> bit 2i
  uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

// Z-order keys of `pts` and the permutation sorting them (LSD radix, 4 x 11 bits).
void zorder_sort(const std::vector<glm::dvec2>& pts, std::vector<uint64_t>& keys,
                 std::vector<uint32_t>& order) {
  const size_t n = pts.size();
  glm::dvec2 mn = pts[0], mx = pts[0];
  for (const auto& p : pts) {
    mn.x = std::min(mn.x, p.x); mn.y = std::min(mn.y, p.y);
    mx.x = std::max(mx.x, p.x); mx.y = std::max(mx.y, p.y);
  }
  constexpr double kTop = double((1u << kZBits) - 1);
  // Monotone in each coordinate (rounding and truncation are), clamped to the range.
  auto q = [&](double v, double lo, double hi) {
    const double ext = hi - lo;
    if (!(ext > 0)) return uint32_t(0);
    return uint32_t(std::min(kTop, (v - lo) * (kTop / ext)));
  };
  std::vector<uint64_t> k0, k1;
  std::vector<uint32_t> o1;
  big_resize(k0, n);
  big_resize(k1, n);
  big_resize(o1, n);
  big_resize(order, n);
  for (size_t i = 0; i < n; ++i) {
    k0[i] = (spread_bits(q(pts[i].x, mn.x, mx.x)) << 1) | spread_bits(q(pts[i].y, mn.y, mx.y));
    order[i] = uint32_t(i);
  }
  constexpr int kDigit = 11, kBuckets = 1 << kDigit;
  std::vector<uint32_t> count(kBuckets);
  for (int pass = 0; pass < 4; ++pass) {
    const int shift = pass * kDigit;
    std::fill(count.begin(), count.end(), 0);
    for (size_t i = 0; i < n; ++i) ++count[(k0[i] >> shift) & (kBuckets - 1)];
    uint32_t sum = 0;
    for (auto& c : count) { const uint32_t t = c; c = sum; sum += t; }
    for (size_t i = 0; i < n; ++i) {
      const uint32_t d = (k0[i] >> shift) & (kBuckets - 1);
      const uint32_t at = count[d]++;
      k1[at] = k0[i];
      o1[at] = order[i];
    }
    k0.swap(k1);
    order.swap(o1);
  }
  keys.swap(k0);
}

}  // namespace

template <geom::Accuracy A>
void divide_and_conquer(Job& job, qe::Mesh& out, bool alternating) {
  const size_t m = job.distinct.size();
  if (m < 2) return;
  // Local ids 0..m-1 = the distinct points in lexicographic order, stored contiguously
  // (plain), or in Z order (alternating: each quadtree cell then is one stretch of
  // memory, for the points and for the edges made while merging it).
  std::vector<glm::dvec2> zlocal;
  std::vector<uint32_t> zmap;
  std::vector<uint64_t> keys;
  if (alternating) {
    std::vector<uint32_t> order;
    zorder_sort(job.sorted, keys, order);
    big_resize(zlocal, m);
    big_resize(zmap, m);
    for (size_t i = 0; i < m; ++i) {
      zlocal[i] = job.sorted[order[i]];
      zmap[i] = job.distinct[order[i]];
    }
  }
  const std::vector<glm::dvec2>& local = alternating ? zlocal : job.sorted;
  const std::vector<uint32_t>& vmap = alternating ? zmap : job.distinct;
  std::vector<uint32_t> ids;
  big_resize(ids, m);
  for (uint32_t i = 0; i < m; ++i) ids[i] = i;
  // A triangulation has at most 3m edges; the merges delete edges as they go and the
  // free list reuses them, so 3m + a margin covers the peak.
  FlatMesh w(3 * m + 2 * kEdgeMargin);
  DivideConquer<A, FlatMesh> dc(local, w);
  Handles root;
  bool broken = false;
  // The top-level cut, where it can be found (it always can for plain cuts).
  size_t at = m / 2;
  int bit = 2 * kZBits - 1, axis = 0;
  if (alternating) {
    const auto c = decltype(dc)::zcut(keys.data(), m, bit);
    at = c.at;
    bit = c.bit - 1;
    axis = c.axis;
  }
  // Large inputs: the two halves of the top-level cut are built in two disjoint
  // record ranges (sized by the 3k-edge bound, which holds with exact signs only),
  // in two threads when that is allowed, then merged here. The ranges, and so the
  // records and the output, are the same with one thread or two.
  if (A != geom::Accuracy::FloatNaive && m >= kSplitPoints && at > 0) {
    FlatMesh part;
    w.split(part, 3 * at + kEdgeMargin);
    DivideConquer<A, FlatMesh> rdc(local, part);
    Handles l, r;
    auto left = [&] {
      l = alternating ? dc.zorder(ids.data(), keys.data(), at, bit) : dc.plain(ids.data(), at);
    };
    auto right = [&] {
      r = alternating ? rdc.zorder(ids.data() + at, keys.data() + at, m - at, bit)
                      : rdc.plain(ids.data() + at, m - at);
    };
    const bool two = util::use_two_threads(m, kSplitPoints);
    // With two threads this one builds the left half: the count covers that.
    progress::Stage stage("Delaunay: divide and conquer", two ? at : m);
    dc.stage = &stage;
    if (!two) rdc.stage = &stage;
    run_two(two, job.res->stats, left, [&] {
      if (!two) rdc.placed = dc.placed;
      right();
    });
    job.res->stats.two_threads = two;
    w.join(part);
    root = alternating ? dc.merge_along(l, r, axis) : dc.merge(l, r);
    broken = rdc.broken;
  } else {
    progress::Stage stage("Delaunay: divide and conquer", m);
    dc.stage = &stage;
    root = alternating ? dc.zorder(ids.data(), keys.data(), m, 2 * kZBits - 1)
                       : dc.plain(ids.data(), m);
  }
  broken = broken || dc.broken;
  if (broken) {
    // Naive signs contradicted each other (a merge that would not end, or one that
    // would delete its own base): terminate with the triangulation exact signs give,
    // and say so (spec 11.2: naive arithmetic may be wrong, but must end and tell).
    job.inconsistent("a merge met contradictory signs; triangulated with filtered exact predicates instead");
    if constexpr (A == geom::Accuracy::FloatNaive) {
      divide_and_conquer<geom::Accuracy::Float>(job, out, alternating);
      return;
    }
  }
  // The hull size, from the result: the outer face is the orbit of the handle (a ccw
  // hull edge, outer face on its right). The caller skips its own hull scan for D&C.
  job.hull_count = 0;
  for (QEdge e = root.le; job.hull_count <= 4 * size_t(m) + 8;) {
    ++job.hull_count;
    e = w.rprev(e);
    if (e == root.le) break;
  }
  write_triangulation<A>(w, out, vmap, local, job);
}

template void divide_and_conquer<geom::Accuracy::FloatNaive>(Job&, qe::Mesh&, bool);
template void divide_and_conquer<geom::Accuracy::Float>(Job&, qe::Mesh&, bool);

}  // namespace slv::algo::dt
