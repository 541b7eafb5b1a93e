// Incremental Delaunay triangulation (Guibas-Stolfi InsertSite, section 8, with
// Lawson's flips), three variants (spec 11.2):
//
//  Incremental         points inserted into a large bounding triangle; location by
//                      a remembering stochastic walk (Devillers, Pion, Teillaud 2002)
//                      from the previous point. At the end the bounding vertices are
//                      removed; the pockets this leaves between the remaining
//                      triangles and the convex hull are filled by ear clipping
//                      (exact orientation tests) and made Delaunay by flips.
//  IncrementalSlow     the same with naive location: every triangle is tested
//                      (O(n) per point, a teaching baseline).
//  IncrementalNoBound  no bounding triangle: the outer face stands for the fan of
//                      triangles around a symbolic vertex at infinity. A point the
//                      walk finds beyond a hull edge is joined to every hull edge it
//                      sees; hull edges are never flipped (the infinite vertex is
//                      outside every circle through the hull).
//
// All variants work in a FlatMesh scratch (dt_flat_mesh.h) over a contiguous copy of
// the points in insertion order, plus the three bounding vertices, and write the
// result into `out` once (edges and faces), so `out` holds exactly the input
// vertices. With FloatNaive the walk, the flips and the pocket fill are capped and a
// contradiction is reported instead of looping.
#include <algorithm>
#include <numeric>
#include <random>

#include <glm/common.hpp>

#include "algorithms/delaunay/dt_flat_mesh.h"
#include "algorithms/delaunay/dt_internal.h"
#include "util/progress.h"

namespace slv::algo::dt {
namespace {

template <geom::Accuracy A, class M>
class Inserter {
 public:
  // bounded: the last three of the npts points are the bounding triangle.
  Inserter(Job& job, M& m, const glm::dvec2* pts, size_t npts, bool naive_locate,
           bool bounded)
      : job_(job), m_(m), g_{pts}, naive_(naive_locate), bounded_(bounded),
        first_bound_(bounded ? uint32_t(npts - 3) : kNone),
        flip_cap_(64 * npts + 1024), walk_cap_(4 * npts + 64) {}

  size_t flips = 0, steps = 0;
  bool broken = false;

  enum class Where { Inside, OnEdge, Outside, Failed };

  // An edge at the point inserted last: where the next walk starts.
  QEdge last_edge() const { return last_; }

  // Inserts x, starting the walk at `hint` (an edge near x).
  void insert(uint32_t x, QEdge hint) {
    QEdge e = hint;
    Where w = naive_ ? scan(x, e) : walk(x, e);
    if (w == Where::Failed) w = scan(x, e);
    switch (w) {
      case Where::Failed: job_.inconsistent("point location found no triangle"); broken = true; return;
      case Where::Outside: insert_outside(x, e); return;
      case Where::OnEdge:
        if (!left_is_triangle(m_, g_, qe::sym(e))) {
          // On a hull edge: the triangle on its left joins the outer face and x then
          // sees its two other edges from outside.
          const QEdge ac = m_.onext(e);
          m_.delete_edge(e);
          insert_outside(x, ac);
          return;
        }
        [[fallthrough]];
      case Where::Inside: insert_inside(x, e, w == Where::OnEdge); return;
    }
  }

  // The first triangle: x off the line of the chain through `any_chain_edge`.
  void insert_beside_chain(uint32_t x, QEdge chain_edge) {
    insert_outside(x, g_.rightof(x, m_, chain_edge) ? chain_edge : qe::sym(chain_edge));
  }

 private:
  bool right_strict(uint32_t x, QEdge e) const { return g_.rightof(x, m_, e); }

  // The three signs of the last triangle are kept, so the walk ends knowing whether x
  // is inside or on an edge without testing again. With the bounding triangle every
  // point is inside it, so crossing an edge always leads into a triangle: the check
  // for the outer face is needed only without the bound.
  Where walk(uint32_t x, QEdge& e) {
    if (!left_is_triangle(m_, g_, e)) e = qe::sym(e);
    if (!left_is_triangle(m_, g_, e)) return Where::Failed;
    for (size_t k = 0; k < walk_cap_; ++k) {
      ++steps;
      const QEdge es[3] = {e, m_.lnext(e), m_.lprev(e)};
      rng_ = rng_ * 6364136223846793005ull + 1442695040888963407ull;
      const int r = int((rng_ >> 33) % 3);
      bool moved = false;
      int on = -1;
      for (int i = 0; i < 3 && !moved; ++i) {
        const int j = (r + i) % 3;
        // We came in across es[0]: x is strictly left of it (tested last step).
        if (j == 0 && k > 0) continue;
        const QEdge f = es[j];
        const int o = g_.orient(x, m_.dest(f), m_.org(f));  // > 0: x right of f
        if (o > 0) {
          if (!bounded_ && !left_is_triangle(m_, g_, qe::sym(f))) { e = f; return Where::Outside; }
          e = qe::sym(f);
          moved = true;
        } else if (o == 0) {
          on = j;
        }
      }
      if (!moved) {
        if (on < 0) return Where::Inside;
        e = es[on];  // x is on the line of one edge, within the closed triangle
        return Where::OnEdge;
      }
    }
    job_.inconsistent("point location walk did not end");
    return Where::Failed;
  }

  // x is in the closed triangle left of e: is it on one of its edges?
  Where classify(uint32_t x, QEdge& e) {
    const QEdge es[3] = {e, m_.lnext(e), m_.lprev(e)};
    for (QEdge f : es)
      if (g_.orient(m_.org(f), m_.dest(f), x) == 0) { e = f; return Where::OnEdge; }
    return Where::Inside;
  }

  // Naive location: test every triangle (and, without a bound, every hull edge).
  Where scan(uint32_t x, QEdge& e) {
    QEdge outside = kNone;
    for (qe::Index ed = 0; ed < m_.edge_capacity(); ++ed) {
      if ((ed & 4095) == 4095) progress::poll();  // O(n) per point: stay cancellable
      if (!m_.edge_alive(ed)) continue;
      for (QEdge q : {qe::primal(ed), qe::sym(qe::primal(ed))}) {
        ++steps;
        if (!left_is_triangle(m_, g_, q)) continue;
        if (right_strict(x, q)) {
          if (outside == kNone && !left_is_triangle(m_, g_, qe::sym(q))) outside = q;
          continue;
        }
        if (right_strict(x, m_.lnext(q)) || right_strict(x, m_.lprev(q))) continue;
        e = q;
        return classify(x, e);
      }
    }
    if (outside != kNone) { e = outside; return Where::Outside; }
    return Where::Failed;
  }

  // Guibas-Stolfi InsertSite for x inside the triangle left of e (or on e).
  void insert_inside(uint32_t x, QEdge e, bool on_edge) {
    if (on_edge) {
      const QEdge t = m_.oprev(e);
      m_.delete_edge(e);
      e = t;
    }
    QEdge base = m_.make_edge();
    m_.set_org(base, m_.org(e));
    m_.set_dest(base, x);
    m_.splice(base, e);
    last_ = base;  // a spoke: flips below never remove it
    const QEdge start = base;
    do {
      base = m_.connect(e, qe::sym(base));
      e = m_.oprev(base);
    } while (m_.lnext(e) != start);
    // Examine the edges of the star polygon, swapping those that fail the circle test.
    for (size_t guard = 0;; ++guard) {
      if (guard > walk_cap_ + flip_cap_) { job_.inconsistent("the star of a point did not close"); broken = true; return; }
      const QEdge t = m_.oprev(e);
      // With exact signs a hull edge never passes the first test (the hull is convex),
      // so only naive signs need the explicit check that a real triangle is behind e.
      // The first test can only fail on the hull: inside the bounding triangle, an edge
      // not between two bounding vertices has a triangle behind it and passes.
      const bool may_fail = A == geom::Accuracy::FloatNaive || !bounded_ ||
                            (m_.org(e) >= first_bound_ && m_.dest(e) >= first_bound_);
      if ((!may_fail || right_strict(m_.dest(t), e)) &&
          (A != geom::Accuracy::FloatNaive || left_is_triangle(m_, g_, qe::sym(e))) &&
          g_.incircle(m_.org(e), m_.dest(t), m_.dest(e), x)) {
        if (flips >= flip_cap_) { job_.inconsistent("too many flips"); broken = true; return; }
        m_.swap(e);
        ++flips;
        e = m_.oprev(e);
      } else if (m_.onext(e) == start) {
        break;
      } else {
        e = m_.lprev(m_.onext(e));
      }
    }
  }

  // x strictly right of hull edge e: join x to the chain of hull edges it sees.
  void insert_outside(uint32_t x, QEdge e) {
    QEdge first = e, last = e;
    for (size_t k = 0; k < walk_cap_; ++k) {
      const QEdge p = qe::sym(m_.oprev(first));
      if (p == last || !right_strict(x, p)) break;
      first = p;
    }
    for (size_t k = 0; k < walk_cap_; ++k) {
      const QEdge q = m_.rprev(last);
      if (q == first || !right_strict(x, q)) break;
      last = q;
    }
    chain_.clear();
    for (QEdge h = first;; h = m_.rprev(h)) {
      chain_.push_back(h);
      if (h == last || chain_.size() > walk_cap_) break;
    }
    QEdge s = m_.make_edge();
    m_.set_org(s, m_.org(first));
    m_.set_dest(s, x);
    m_.splice(s, m_.oprev(first));
    last_ = s;  // an edge at x that no flip removes (the flips are away from x)
    for (QEdge h : chain_) s = qe::sym(m_.connect(s, qe::sym(h)));
    stack_.assign(chain_.begin(), chain_.end());
    if (!lawson_flips(m_, g_, stack_, flip_cap_ - std::min(flip_cap_, flips), flips)) {
      job_.inconsistent("too many flips");
      broken = true;
    }
  }

  Job& job_;
  M& m_;
  Geo<A> g_;
  bool naive_, bounded_;
  uint32_t first_bound_;
  QEdge last_ = kNone;
  size_t flip_cap_, walk_cap_;
  uint64_t rng_ = 0x9e3779b97f4a7c15ull;
  std::vector<QEdge> chain_, stack_;
};

// Fills the pockets left between the triangles and the convex hull after the
// bounding vertices are gone: ear clipping per pocket, then flips. False if a
// pocket could not be clipped (then the caller falls back).
template <geom::Accuracy A, class M>
bool fill_pockets(QEdge e0, const std::vector<uint8_t>& on_hull, size_t npts,
                  M& m, const Geo<A>& g, size_t& flips) {
  // e0: an edge out of a vertex on the hull (the lexicographic minimum).
  if (e0 == kNone) return false;
  // An edge out of start_v with the outer face on its right.
  QEdge b = kNone;
  for (QEdge e = e0;;) {
    if (left_is_triangle(m, g, e) && !left_is_triangle(m, g, qe::sym(e))) { b = e; break; }
    e = m.onext(e);
    if (e == e0) break;
  }
  if (b == kNone) return false;
  std::vector<QEdge> cycle;
  for (QEdge e = b;;) {
    cycle.push_back(e);
    e = m.rprev(e);
    if (e == b) break;
    if (cycle.size() > 4 * npts + 8) return false;
  }
  std::vector<QEdge> stack, pocket;
  size_t i = 0;
  while (i < cycle.size()) {
    size_t j = i + 1;
    while (j < cycle.size() && !on_hull[m.org(cycle[j])]) ++j;
    if (j - i > 1) {
      pocket.assign(cycle.begin() + i, cycle.begin() + j);
      if (pocket.size() > 4096) return false;
      while (pocket.size() > 1) {
        bool clipped = false;
        for (size_t k = 0; k + 1 < pocket.size() && !clipped; ++k) {
          const uint32_t a = m.org(pocket[k]), v = m.dest(pocket[k]), c = m.dest(pocket[k + 1]);
          if (g.orient(a, v, c) >= 0) continue;  // not reflex for the triangles
          bool empty = true;
          for (size_t t = 0; t <= pocket.size() && empty; ++t) {
            const uint32_t q = t < pocket.size() ? m.org(pocket[t]) : m.dest(pocket.back());
            if (q == a || q == v || q == c) continue;
            if (g.orient(a, c, q) >= 0 && g.orient(c, v, q) >= 0 && g.orient(v, a, q) >= 0) empty = false;
          }
          if (!empty) continue;
          const QEdge ne = m.connect(qe::sym(pocket[k]), qe::sym(pocket[k + 1]));
          stack.push_back(pocket[k]);
          stack.push_back(pocket[k + 1]);
          stack.push_back(ne);
          pocket[k] = ne;
          pocket.erase(pocket.begin() + k + 1);
          clipped = true;
        }
        if (!clipped) return false;
      }
    }
    i = j;
  }
  return lawson_flips(m, g, stack, 64 * npts + 1024, flips);
}

const char* stage_name(bool naive_locate) {
  return naive_locate ? "Delaunay: inserting points (exhaustive location, quadratic)"
                      : "Delaunay: inserting points";
}

// The work done after inserting k points, for the progress bar: exhaustive location
// costs in proportion to the triangles so far, so its work grows as k squared.
size_t work(bool naive_locate, size_t k) { return naive_locate ? k * k : k; }

}  // namespace

template <geom::Accuracy A>
void incremental(Job& job, qe::Mesh& out, bool bounded, bool naive_locate) {
  const auto& pts = *job.pts;
  // Insertion order: input order, or BRIO when randomized.
  // Local id k = the k-th point inserted, stored contiguously (the walk and the flips
  // then touch memory in insertion order); vmap takes them back to input ids.
  std::vector<uint32_t> order;
  std::vector<glm::dvec2> local;
  if (job.randomize && !naive_locate) {
    brio_order(job, 0x5eedULL, order, local);
  } else {
    order = job.distinct;
    std::sort(order.begin(), order.end());
    if (job.randomize) {
      std::mt19937_64 rng(0x5eedULL);
      std::shuffle(order.begin(), order.end(), rng);
    }
    big_resize(local, order.size());
    for (size_t k = 0; k < order.size(); ++k) local[k] = pts[order[k]];
  }
  const uint32_t m = uint32_t(order.size());
  std::vector<uint32_t> vmap(order);
  FlatMesh w(3 * size_t(m) + 64);
  auto write = [&] { write_triangulation<A>(w, out, vmap, local, job); };
  if (!bounded) {
    // Points collinear with the first two form a chain until the first one off it.
    uint32_t k = 2;
    Geo<A> g{local.data()};
    while (k < m && g.orient(0, 1, k) == 0) ++k;
    if (k >= m) {
      // Naive signs call every point collinear where exact ones did not (11 points
      // near 1e-301: every product underflows to 0): there is no point off the chain
      // to start from. Triangulate with exact signs, and say so.
      job.inconsistent("naive signs found every point collinear; triangulated with filtered exact predicates");
      if constexpr (A == geom::Accuracy::FloatNaive) incremental<geom::Accuracy::Float>(job, out, bounded, naive_locate);
      return;
    }
    std::vector<uint32_t> chain(k);
    for (uint32_t i = 0; i < k; ++i) chain[i] = i;
    std::sort(chain.begin(), chain.end(), [&](uint32_t a, uint32_t b) {
      return local[a].x < local[b].x || (local[a].x == local[b].x && local[a].y < local[b].y);
    });
    const QEdge first = build_chain(chain, w);
    Inserter<A, FlatMesh> ins(job, w, local.data(), m, naive_locate, false);
    ins.insert_beside_chain(k, first);
    progress::Stage stage(stage_name(naive_locate), work(naive_locate, m));
    for (uint32_t i = k + 1; i < m && !ins.broken; ++i) {
      ins.insert(i, ins.last_edge());
      stage.advance(work(naive_locate, i));
    }
    job.res->stats.flips += ins.flips;
    job.res->stats.walk_steps += ins.steps;
    write();
    return;
  }
  // A triangle far around the points (inradius 10x the bounding box size).
  glm::dvec2 mn = local[0], mx = mn;
  for (const auto& p : local) { mn = glm::min(mn, p); mx = glm::max(mx, p); }
  const glm::dvec2 c = (mn + mx) * 0.5;
  double r = std::max(mx.x - mn.x, mx.y - mn.y);
  if (!(r > 0)) r = 1;
  local.push_back(c + 20.0 * r * glm::dvec2{0.0, 1.0});
  local.push_back(c + 20.0 * r * glm::dvec2{-0.8660254037844386, -0.5});
  local.push_back(c + 20.0 * r * glm::dvec2{0.8660254037844386, -0.5});
  const uint32_t b0 = m, b1 = m + 1, b2 = m + 2;
  for (uint32_t b = b0; b <= b2; ++b) vmap.push_back(kNone);
  QEdge e1;
  {
    e1 = w.make_edge();
    const QEdge e2 = w.make_edge();
    w.set_org(e1, b0); w.set_dest(e1, b1);
    w.set_org(e2, b1); w.set_dest(e2, b2);
    w.splice(qe::sym(e1), e2);
    w.connect(e2, e1);
  }
  Inserter<A, FlatMesh> ins(job, w, local.data(), m + 3, naive_locate, true);
  progress::Stage stage(stage_name(naive_locate), work(naive_locate, m));
  for (uint32_t i = 0; i < m && !ins.broken; ++i) {
    ins.insert(i, i == 0 ? e1 : ins.last_edge());
    stage.advance(work(naive_locate, i));
  }
  job.res->stats.flips += ins.flips;
  job.res->stats.walk_steps += ins.steps;
  // Remove the bounding vertices: every edge touching one (one pass over the records).
  // On the way, find an edge out of the lexicographic minimum, a hull vertex.
  uint32_t start_v = 0;
  for (uint32_t k = 0; k < m; ++k)
    if (order[k] == job.distinct.front()) start_v = k;
  for (uint32_t ed = 0; ed < w.edge_capacity(); ++ed) {
    if (!w.edge_alive(ed)) continue;
    const QEdge e = qe::primal(ed);
    if (w.org(e) >= b0 || w.dest(e) >= b0) w.delete_edge(e);
  }
  QEdge e0 = kNone;
  for (uint32_t ed = 0; ed < w.edge_capacity() && e0 == kNone; ++ed) {
    if (!w.edge_alive(ed)) continue;
    const QEdge e = qe::primal(ed);
    if (w.org(e) == start_v) e0 = e;
    else if (w.dest(e) == start_v) e0 = qe::sym(e);
  }
  Geo<A> g{local.data()};
  std::vector<uint8_t> on_hull(m + 3, 0);
  for (uint32_t k = 0; k < m; ++k) on_hull[k] = job.on_hull[order[k]];
  size_t flips = 0;
  // A triangulation of the convex hull of m points, h of them on its boundary, has
  // 3m - h - 3 edges. Fewer after the pocket fill means a pocket was not seen: with
  // many collinear hull points the bound's triangles can leave a dangling chain of
  // hull edges whose hull vertices split the boundary walk into pockets of one edge
  // (1000 collinear points plus one off the line kept 294 of 999 triangles).
  const bool filled = !ins.broken && fill_pockets(e0, on_hull, m, w, g, flips);
  const bool complete = job.hull_count < 3 || w.live_edges() == 3 * size_t(m) - job.hull_count - 3;
  if (!ins.broken && (!filled || !complete)) {
    // A pocket we could not clip or did not find (degenerate configurations only):
    // build the same triangulation without a bound instead, and say so in the stats.
    ++job.res->stats.fallbacks;
    incremental<A>(job, out, false, false);
    return;
  }
  job.res->stats.flips += flips;
  write();
}

template void incremental<geom::Accuracy::FloatNaive>(Job&, qe::Mesh&, bool, bool);
template void incremental<geom::Accuracy::Float>(Job&, qe::Mesh&, bool, bool);

}  // namespace slv::algo::dt
