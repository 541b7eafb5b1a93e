// Incremental Delaunay + constraint insertion by flips + domain flood fill.
#include "algorithms/generalface/insertion_cdt.h"

#include "algorithms/delaunay/delaunay.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <random>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace slv::algo::gf {

using geom::orient2d;
using glm::dvec2;

namespace {

struct Builder {
  Tri2& T;
  std::vector<dvec2>& P;
  geom::Accuracy acc;
  std::vector<uint32_t> vtri;  // a triangle incident to each vertex
  uint32_t last = 0;           // where the next walk starts
  size_t flips = 0;

  int idx(uint32_t t, uint32_t a) const {
    for (int i = 0; i < 3; ++i) if (T.v[t][i] == a) return i;
    return -1;
  }
  void touch(uint32_t t) { for (uint32_t a : T.v[t]) vtri[a] = t; }
  void do_flip(uint32_t t, int i) {
    const uint32_t u = T.nb[t][i];
    T.flip(t, i);
    touch(t);
    touch(u);
    ++flips;
  }

  // Walks to the triangle containing p (inside or on its boundary).
  uint32_t locate(dvec2 p) {
    uint32_t t = last;
    for (size_t steps = 0; steps < 4 * T.size() + 16; ++steps) {
      int moved = -1;
      // Start the edge tests at a varying edge so degenerate walks cannot cycle.
      const int s = static_cast<int>(steps % 3);
      for (int k = 0; k < 3; ++k) {
        const int i = (s + k) % 3;
        if (orient2d(P[T.v[t][i]], P[T.v[t][(i + 1) % 3]], p, acc) < 0 && T.nb[t][i] != kNo) { moved = i; break; }
      }
      if (moved < 0) return t;
      t = T.nb[t][moved];
    }
    // Fallback (naive arithmetic only): a linear scan.
    for (uint32_t t2 = 0; t2 < T.size(); ++t2) {
      bool in = true;
      for (int i = 0; i < 3; ++i) in = in && orient2d(P[T.v[t2][i]], P[T.v[t2][(i + 1) % 3]], p, acc) >= 0;
      if (in) return t2;
    }
    return t;
  }

  void legalize(std::vector<uint32_t>& stack) {
    while (!stack.empty()) {
      const uint32_t h = stack.back();
      stack.pop_back();
      const uint32_t t = h / 3;
      const int i = static_cast<int>(h % 3);
      const uint32_t u = T.nb[t][i];
      if (u == kNo || T.con[t][i]) continue;
      const uint32_t a = T.v[t][i], b = T.v[t][(i + 1) % 3], c = T.v[t][(i + 2) % 3];
      const int j = idx(u, b);
      const uint32_t d = T.v[u][(j + 2) % 3];
      if (geom::incircle(P[a], P[b], P[c], P[d], acc) <= 0) continue;
      if (orient2d(P[c], P[a], P[d], acc) <= 0 || orient2d(P[d], P[b], P[c], acc) <= 0) continue;
      if (flips > 200 * T.size() + 100000) return;  // naive arithmetic can cycle
      do_flip(t, i);
      // t = (a, d, c), u = (d, b, c): the outer edges are t:0, u:0, u:1, t:2.
      stack.push_back(3 * t + 0);
      stack.push_back(3 * u + 0);
      stack.push_back(3 * u + 1);
      stack.push_back(3 * t + 2);
    }
  }

  // Inserts vertex q; returns the existing vertex if q coincides with one.
  uint32_t insert(uint32_t q) {
    const dvec2 p = P[q];
    const uint32_t t = locate(p);
    for (uint32_t a : T.v[t]) if (P[a] == p) return a;
    int on = -1;
    for (int i = 0; i < 3; ++i)
      if (orient2d(P[T.v[t][i]], P[T.v[t][(i + 1) % 3]], p, acc) == 0) on = i;
    std::vector<uint32_t> stack;
    if (on < 0) {
      // Split t = (a, b, c) into (a, b, q), (b, c, q), (c, a, q).
      const auto [a, b, c] = T.v[t];
      const auto n0 = T.nb[t];
      const uint32_t t1 = static_cast<uint32_t>(T.size()), t2 = t1 + 1;
      T.v[t] = {a, b, q};
      T.v.push_back({b, c, q});
      T.v.push_back({c, a, q});
      T.nb[t] = {n0[0], t1, t2};
      T.nb.push_back({n0[1], t2, t});
      T.nb.push_back({n0[2], t, t1});
      T.con.push_back({0, 0, 0});
      T.con.push_back({0, 0, 0});
      auto repoint = [&](uint32_t n, uint32_t from, uint32_t to) {
        if (n == kNo) return;
        for (int k = 0; k < 3; ++k) if (T.nb[n][k] == from) { T.nb[n][k] = to; return; }
      };
      repoint(n0[1], t, t1);
      repoint(n0[2], t, t2);
      touch(t); touch(t1); touch(t2);
      stack = {3 * t, 3 * t1, 3 * t2};
      last = t;
    } else {
      // q on edge `on` of t = (a, b, c) with neighbour u = (b, a, d): four triangles.
      const uint32_t a = T.v[t][on], b = T.v[t][(on + 1) % 3], c = T.v[t][(on + 2) % 3];
      const uint32_t u = T.nb[t][on];
      const uint32_t n_bc = T.nb[t][(on + 1) % 3], n_ca = T.nb[t][(on + 2) % 3];
      const uint32_t t1 = static_cast<uint32_t>(T.size());
      T.v[t] = {c, a, q};             // edges (c,a) (a,q) (q,c)
      T.v.push_back({b, c, q});       // t1: (b,c) (c,q) (q,b)
      T.nb.push_back({n_bc, t, kNo});
      T.con.push_back({0, 0, 0});
      T.nb[t] = {n_ca, kNo, t1};
      auto repoint = [&](uint32_t n, uint32_t from, uint32_t to) {
        if (n == kNo) return;
        for (int k = 0; k < 3; ++k) if (T.nb[n][k] == from) { T.nb[n][k] = to; return; }
      };
      repoint(n_bc, t, t1);
      stack = {3 * t, 3 * t1};
      if (u != kNo) {
        const int j = idx(u, b);  // u = (b, a, d)
        const uint32_t d = T.v[u][(j + 2) % 3];
        const uint32_t n_ad = T.nb[u][(j + 1) % 3], n_db = T.nb[u][(j + 2) % 3];
        const uint32_t u1 = static_cast<uint32_t>(T.size());
        T.v[u] = {a, d, q};           // (a,d) (d,q) (q,a)
        T.v.push_back({d, b, q});     // u1: (d,b) (b,q) (q,d)
        T.nb[u] = {n_ad, u1, t};
        T.nb.push_back({n_db, t1, u});
        T.con.push_back({0, 0, 0});
        repoint(n_db, u, u1);
        T.nb[t][1] = u;   // (a,q) | (q,a) in u
        T.nb[t1][2] = u1; // (q,b) | (b,q) in u1
        touch(u); touch(u1);
        stack.push_back(3 * u);
        stack.push_back(3 * u1);
      }
      touch(t); touch(t1);
      last = t;
    }
    legalize(stack);
    return q;
  }

  // The triangle and index where the directed edge a -> b starts, or kNo.
  std::pair<uint32_t, int> find_edge(uint32_t a, uint32_t b) const {
    const uint32_t t0 = vtri[a];
    uint32_t t = t0;
    // Counter-clockwise around a, then clockwise if the fan is open.
    for (int dir = 0; dir < 2; ++dir) {
      t = t0;
      for (size_t guard = 0; guard < T.size() + 1; ++guard) {
        const int i = idx(t, a);
        if (T.v[t][(i + 1) % 3] == b) return {t, i};
        const uint32_t n = dir == 0 ? T.nb[t][(i + 2) % 3] : T.nb[t][i];
        if (n == kNo || n == t0) break;
        t = n;
      }
    }
    return {kNo, 0};
  }
};

}  // namespace

namespace {

// The starting triangulation from the terrain node's algorithms (slv_delaunay): the
// triangles of its mesh, duplicate points mapped to their representative.
bool terrain_start(const PlanarFace& face, int type, bool randomize, Tri2& T,
                   std::vector<uint32_t>& alias, std::string* note) {
  qe::Mesh dm;
  const DelaunayResult dr = delaunay(face.pts, static_cast<DelaunayType>(type), face.acc, randomize, dm);
  if (!dr.ok || dr.inconsistent || dr.representative.size() != face.size()) {
    *note = std::string("the ") + to_string(static_cast<DelaunayType>(type)) +
            " triangulation was not usable" + (dr.errors.empty() ? std::string() : ": " + dr.errors[0]) +
            "; used the built-in incremental Delaunay";
    return false;
  }
  T = Tri2{};
  for (qe::Index f = 0; f < dm.face_count(); ++f) {
    if (dm.is_hole(f) || dm.face_edge(f) == qe::kNone) continue;
    const qe::QEdge e = dm.face_edge(f);
    T.add(dm.org(e), dm.org(dm.lnext(e)), dm.org(dm.lnext(dm.lnext(e))));
  }
  T.build_adjacency(face.size());
  alias = dr.representative;
  return true;
}

}  // namespace

bool triangulate_by_insertion(const PlanarFace& face, int type, bool randomize, Tri2& T,
                              std::vector<dvec2>& pts, std::vector<glm::dvec3>& pts3,
                              std::vector<std::array<uint32_t, 2>>& constraints,
                              InsertionStats& st, std::string* error) {
  const uint32_t n = static_cast<uint32_t>(face.size());
  std::vector<dvec2> P = face.pts;
  std::vector<uint32_t> alias(n);
  const bool terrain = type >= 0 && type <= 5 && terrain_start(face, type, randomize, T, alias, &st.note);
  if (terrain) {
    st.start = to_string(static_cast<DelaunayType>(type));
  } else {
    st.start = "built-in incremental";
    dvec2 lo(1e300), hi(-1e300);
    for (const dvec2& p : P) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
    const dvec2 c = 0.5 * (lo + hi);
    const double r = std::max(hi.x - lo.x, hi.y - lo.y) + 1.0;
    // A bounding triangle far outside: it is removed by the flood fill, and the inside
    // is separated from it by the outer contour's constrained edges, so its position
    // cannot change the inside CDT.
    P.push_back(c + dvec2(-1000 * r, -1000 * r));
    P.push_back(c + dvec2(1000 * r, -1000 * r));
    P.push_back(c + dvec2(0, 1000 * r));
    T = Tri2{};
    T.v.push_back({n, n + 1, n + 2});
    T.nb.push_back({kNo, kNo, kNo});
    T.con.push_back({0, 0, 0});
  }
  Builder B{T, P, face.acc, std::vector<uint32_t>(P.size(), 0)};
  if (terrain) {
    for (uint32_t t = 0; t < T.size(); ++t) B.touch(t);
  } else {
    // Insertion order: a fixed-seed shuffle (`random`) or a snake through grid rows so
    // each walk starts near its target.
    dvec2 lo(1e300), hi(-1e300);
    for (uint32_t i = 0; i < n; ++i) { lo = glm::min(lo, P[i]); hi = glm::max(hi, P[i]); }
    std::vector<uint32_t> order(n);
    for (uint32_t i = 0; i < n; ++i) order[i] = i;
    if (randomize) {
      std::mt19937 rng(12345);
      std::shuffle(order.begin(), order.end(), rng);
    } else {
      const double rows = std::max(1.0, std::sqrt(n / 4.0));
      const double h = std::max(hi.y - lo.y, 1e-300) / rows;
      auto row = [&](uint32_t i) { return std::min<long>(static_cast<long>(rows) - 1, static_cast<long>((P[i].y - lo.y) / h)); };
      std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        const long ra = row(a), rb = row(b);
        if (ra != rb) return ra < rb;
        return (ra & 1) ? P[a].x > P[b].x : P[a].x < P[b].x;
      });
    }
    for (uint32_t i : order) alias[i] = B.insert(i);
  }
  for (uint32_t i = 0; i < n; ++i) st.welded += alias[i] != i;

  // ---- constraints
  std::vector<std::array<uint32_t, 2>> todo;
  for (uint32_t i = 0; i < n; ++i) todo.push_back({alias[i], alias[face.next(i)]});
  std::vector<std::array<uint32_t, 2>> done;
  std::vector<uint32_t> fan;
  while (!todo.empty()) {
    auto [a, b] = todo.back();
    todo.pop_back();
    if (a == b) continue;
    auto [te, ie] = B.find_edge(a, b);
    if (te != kNo) { done.push_back({a, b}); continue; }
    // Find the first crossed edge (x right of a->b, y left) in a's fan, or a vertex on
    // ab. The fan is open at the convex hull (terrain start): collect both directions.
    std::deque<std::array<uint32_t, 2>> crossing;
    uint32_t split = kNo;
    {
      fan.clear();
      const uint32_t t0 = B.vtri[a];
      bool open = false;
      for (uint32_t t = t0;;) {
        fan.push_back(t);
        const uint32_t nx = T.nb[t][(B.idx(t, a) + 2) % 3];
        if (nx == kNo) { open = true; break; }
        if (nx == t0 || fan.size() > T.size()) break;
        t = nx;
      }
      if (open) {
        for (uint32_t t = T.nb[t0][B.idx(t0, a)]; t != kNo && fan.size() <= T.size(); t = T.nb[t][B.idx(t, a)]) fan.push_back(t);
      }
      bool found = false;
      for (uint32_t t : fan) {
        const int i = B.idx(t, a);
        const uint32_t x = T.v[t][(i + 1) % 3], y = T.v[t][(i + 2) % 3];
        const int ox = orient2d(P[a], P[b], P[x], B.acc), oy = orient2d(P[a], P[b], P[y], B.acc);
        if (ox == 0 && glm::dot(P[x] - P[a], P[b] - P[a]) > 0) { split = x; found = true; break; }
        if (oy == 0 && glm::dot(P[y] - P[a], P[b] - P[a]) > 0) { split = y; found = true; break; }
        if (ox < 0 && oy > 0) { crossing.push_back({x, y}); found = true; break; }
      }
      if (!found) { *error = "internal error: constraint insertion found no way out of a vertex"; return false; }
    }
    if (split == kNo) {
      // Walk along ab through the crossed triangles.
      uint32_t x = crossing.back()[0], y = crossing.back()[1];
      for (size_t guard = 0;; ++guard) {
        if (guard > T.size() + 4) { *error = "internal error: constraint walk did not end"; return false; }
        auto [tt, ii] = B.find_edge(y, x);  // the triangle beyond edge x-y
        if (tt == kNo) { *error = "internal error: constraint walk left the mesh"; return false; }
        const uint32_t z = T.v[tt][(ii + 2) % 3];
        if (z == b) break;
        const int oz = orient2d(P[a], P[b], P[z], B.acc);
        if (oz == 0) { split = z; break; }
        if (oz > 0) y = z; else x = z;
        crossing.push_back({x, y});
      }
    }
    if (split != kNo) {
      // A vertex on the constraint: insert a-split and split-b instead.
      ++st.split_constraints;
      todo.push_back({split, b});
      todo.push_back({a, split});
      continue;
    }
    // Sloan: flip crossed edges whose quadrilateral is convex until none crosses ab.
    size_t stuck = 0;
    while (!crossing.empty()) {
      auto [x, y] = crossing.front();
      crossing.pop_front();
      auto [tt, ii] = B.find_edge(x, y);
      if (tt == kNo) { *error = "internal error: lost a crossing edge"; return false; }
      const uint32_t u = T.nb[tt][ii];
      const uint32_t cc = T.v[tt][(ii + 2) % 3];
      const uint32_t d = T.v[u][(B.idx(u, y) + 2) % 3];
      const bool convex = orient2d(P[cc], P[x], P[d], B.acc) > 0 && orient2d(P[d], P[y], P[cc], B.acc) > 0;
      if (!convex) {
        crossing.push_back({x, y});
        if (++stuck > 4 * crossing.size() + 64) { *error = "constraint insertion did not converge (naive arithmetic?)"; return false; }
        continue;
      }
      stuck = 0;
      B.do_flip(tt, ii);
      // The new diagonal cc-d: still crossing ab properly?
      const int o1 = orient2d(P[a], P[b], P[cc], B.acc), o2 = orient2d(P[a], P[b], P[d], B.acc);
      const int o3 = orient2d(P[cc], P[d], P[a], B.acc), o4 = orient2d(P[cc], P[d], P[b], B.acc);
      if (o1 * o2 < 0 && o3 * o4 < 0) crossing.push_back(o1 < 0 ? std::array<uint32_t, 2>{cc, d} : std::array<uint32_t, 2>{d, cc});
    }
    auto [tf, jf] = B.find_edge(a, b);
    if (tf == kNo) { *error = "internal error: constraint missing after insertion"; return false; }
    T.con[tf][jf] = 1;
    const uint32_t u = T.nb[tf][jf];
    if (u != kNo) T.con[u][B.idx(u, b)] = 1;
    done.push_back({a, b});
  }
  for (const auto& e : done) {
    auto [t1, i1] = B.find_edge(e[0], e[1]);
    if (t1 != kNo) {
      T.con[t1][i1] = 1;
      const uint32_t u = T.nb[t1][i1];
      if (u != kNo) T.con[u][B.idx(u, e[1])] = 1;
    }
  }
  // Constrained Delaunay everywhere (no flip crosses a constrained edge).
  bool converged = true;
  st.flips = B.flips + T.make_delaunay(P, face.acc, &converged);

  // ---- flood fill: the nesting level of a triangle is the number of constrained edges
  // crossed to reach it from outside (the bounding triangle, or across the convex hull);
  // odd levels are inside the face. Level by level: a triangle across a constrained
  // edge is only a candidate for the next level.
  std::vector<int> level(T.size(), -1);
  std::vector<std::vector<uint32_t>> frontier(2);
  for (uint32_t t = 0; t < T.size(); ++t) {
    if (!terrain) {
      for (uint32_t a : T.v[t]) if (a >= n) { frontier[0].push_back(t); break; }
      continue;
    }
    for (int i = 0; i < 3; ++i)
      if (T.nb[t][i] == kNo) frontier[T.con[t][i] ? 1 : 0].push_back(t);
  }
  std::vector<uint32_t> queue;
  for (size_t L = 0; L < frontier.size(); ++L) {
    queue.clear();
    for (uint32_t t : frontier[L]) if (level[t] < 0) { level[t] = static_cast<int>(L); queue.push_back(t); }
    for (size_t k = 0; k < queue.size(); ++k) {
      const uint32_t t = queue[k];
      for (int i = 0; i < 3; ++i) {
        const uint32_t u = T.nb[t][i];
        if (u == kNo || level[u] >= 0) continue;
        if (T.con[t][i]) {
          if (frontier.size() <= L + 1) frontier.emplace_back();
          frontier[L + 1].push_back(u);
        } else {
          level[u] = static_cast<int>(L);
          queue.push_back(u);
        }
      }
    }
  }
  // ---- compact: inside triangles, used vertices only.
  std::vector<uint32_t> remap(n, kNo);
  Tri2 out;
  pts.clear();
  pts3.clear();
  for (uint32_t t = 0; t < T.size(); ++t) {
    if (level[t] < 0 || level[t] % 2 == 0) continue;
    std::array<uint32_t, 3> tv;
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = T.v[t][i];
      if (remap[a] == kNo) { remap[a] = static_cast<uint32_t>(pts.size()); pts.push_back(face.pts[a]); pts3.push_back(face.pts3[a]); }
      tv[i] = remap[a];
    }
    out.add(tv[0], tv[1], tv[2]);
  }
  constraints.clear();
  for (const auto& e : done)
    if (remap[e[0]] != kNo && remap[e[1]] != kNo) constraints.push_back({remap[e[0]], remap[e[1]]});
  out.build_adjacency(pts.size());
  out.mark_constraints(pts.size(), constraints);
  T = std::move(out);
  return true;
}

}  // namespace slv::algo::gf
