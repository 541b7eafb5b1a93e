// y-monotone partition by a plane sweep, then the stack triangulation of each piece.
#include "algorithms/generalface/monotone.h"

#include <algorithm>
#include <set>

namespace slv::algo::gf {

using geom::orient2d;
using glm::dvec2;

namespace {

enum class VType : uint8_t { Start, End, Split, Merge, Regular };

struct Sweep {
  const PlanarFace& f;
  geom::Accuracy acc;
  explicit Sweep(const PlanarFace& face) : f(face), acc(face.acc) {}

  // p is processed before q.
  bool above(uint32_t p, uint32_t q) const {
    const dvec2 &a = f.pts[p], &b = f.pts[q];
    return a.y > b.y || (a.y == b.y && a.x < b.x);
  }
  // Edge e runs from vertex e to f.next(e).
  uint32_t top(uint32_t e) const { const uint32_t n = f.next(e); return above(e, n) ? e : n; }
  uint32_t bot(uint32_t e) const { const uint32_t n = f.next(e); return above(e, n) ? n : e; }
  // The edge passes strictly left of point p (p is right of it going upwards).
  bool left_of(uint32_t e, dvec2 p) const {
    return orient2d(f.pts[bot(e)], f.pts[top(e)], p, acc) < 0;
  }
};

struct PointKey { dvec2 p; };

struct StatusLess {
  const Sweep* s;
  using is_transparent = void;
  bool operator()(uint32_t a, uint32_t b) const {
    if (a == b) return false;
    const uint32_t ta = s->top(a), tb = s->top(b);
    if (ta == tb) {
      // Never both active in valid input; order by the bottoms for a strict order.
      return orient2d(s->f.pts[ta], s->f.pts[s->bot(a)], s->f.pts[s->bot(b)], s->acc) < 0;
    }
    // Compare at the later of the two tops, where both edges cross the sweep line.
    if (s->above(tb, ta)) return !s->left_of(b, s->f.pts[ta]);
    return s->left_of(a, s->f.pts[tb]);
  }
  bool operator()(uint32_t e, const PointKey& k) const { return s->left_of(e, k.p); }
  bool operator()(const PointKey& k, uint32_t e) const { return !s->left_of(e, k.p); }
};

// Sorts the neighbours of a vertex counter-clockwise (exact: half-plane, then orient).
struct AngleLess {
  dvec2 c;
  geom::Accuracy acc;
  static int half(dvec2 d) { return (d.y > 0 || (d.y == 0 && d.x > 0)) ? 0 : 1; }
  bool operator()(dvec2 a, dvec2 b) const {
    const int ha = half(a - c), hb = half(b - c);
    if (ha != hb) return ha < hb;
    return orient2d(c, a, b, acc) > 0;
  }
};

}  // namespace

MonotoneStats triangulate_monotone(const PlanarFace& face, Tri2& out) {
  MonotoneStats st;
  const uint32_t n = static_cast<uint32_t>(face.size());
  Sweep sw(face);
  const geom::Accuracy acc = face.acc;
  const auto& P = face.pts;

  std::vector<uint32_t> order(n), nxt(n), prv(n);
  for (uint32_t i = 0; i < n; ++i) { order[i] = i; nxt[i] = face.next(i); prv[i] = face.prev(i); }
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return sw.above(a, b); });

  std::vector<VType> type(n);
  for (uint32_t v = 0; v < n; ++v) {
    const uint32_t u = prv[v], w = nxt[v];
    const bool ub = sw.above(v, u), wb = sw.above(v, w);  // neighbour below v
    const int o = orient2d(P[u], P[v], P[w], acc);
    if (ub && wb) type[v] = o > 0 ? VType::Start : VType::Split;
    else if (!ub && !wb) type[v] = o > 0 ? VType::End : VType::Merge;
    else type[v] = VType::Regular;
  }

  // ---- the sweep
  StatusLess less{&sw};
  std::set<uint32_t, StatusLess> status(less);
  std::vector<std::set<uint32_t, StatusLess>::iterator> where(n, status.end());
  std::vector<uint32_t> helper(n, kNo);
  std::vector<std::array<uint32_t, 2>> diag;
  auto left_edge = [&](uint32_t v) {
    auto it = status.lower_bound(PointKey{P[v]});
    // Valid input always has an edge to the left of a split, merge or inner regular vertex.
    return it == status.begin() ? kNo : *std::prev(it);
  };
  auto insert = [&](uint32_t e, uint32_t h) { where[e] = status.insert(e).first; helper[e] = h; };
  auto erase = [&](uint32_t e) { if (where[e] != status.end()) { status.erase(where[e]); where[e] = status.end(); } };
  auto fix_up = [&](uint32_t e, uint32_t v) {
    if (e != kNo && helper[e] != kNo && type[helper[e]] == VType::Merge) diag.push_back({v, helper[e]});
  };
  for (uint32_t v : order) {
    const uint32_t ep = prv[v];  // edge prv(v) -> v
    switch (type[v]) {
      case VType::Start: insert(v, v); break;
      case VType::End: fix_up(ep, v); erase(ep); break;
      case VType::Split: {
        const uint32_t ej = left_edge(v);
        if (ej != kNo) { diag.push_back({v, helper[ej]}); helper[ej] = v; }
        insert(v, v);
        break;
      }
      case VType::Merge: {
        fix_up(ep, v);
        erase(ep);
        const uint32_t ej = left_edge(v);
        if (ej != kNo) { fix_up(ej, v); helper[ej] = v; }
        break;
      }
      case VType::Regular:
        if (sw.above(prv[v], v)) {  // boundary goes down here: the interior is to the right
          fix_up(ep, v);
          erase(ep);
          insert(v, v);
        } else {
          const uint32_t ej = left_edge(v);
          if (ej != kNo) { fix_up(ej, v); helper[ej] = v; }
        }
        break;
    }
  }
  st.diagonals = diag.size();

  // ---- pieces: faces of contour edges + diagonals, interior on the left. Half-edge ids:
  // contour edge v -> nxt[v] is v; diagonal k is n + 2k (a -> b) and n + 2k + 1 (b -> a).
  const uint32_t H = n + 2 * static_cast<uint32_t>(diag.size());
  auto h_from = [&](uint32_t h) { return h < n ? h : diag[(h - n) / 2][(h - n) % 2]; };
  auto h_to = [&](uint32_t h) { return h < n ? nxt[h] : diag[(h - n) / 2][1 - (h - n) % 2]; };
  // Rings only at vertices with diagonals: (neighbour, out half-edge or kNo) ccw.
  std::vector<uint32_t> ring_first(n + 1, 0);
  {
    std::vector<uint32_t> deg(n, 0);
    for (const auto& d : diag) { ++deg[d[0]]; ++deg[d[1]]; }
    // A vertex with diagonals has its two contour neighbours in the ring as well.
    for (uint32_t v = 0; v < n; ++v) ring_first[v + 1] = ring_first[v] + (deg[v] ? deg[v] + 2 : 0);
  }
  struct Slot { uint32_t nbr, out; };
  std::vector<Slot> ring(ring_first[n]);
  {
    std::vector<uint32_t> fill(ring_first.begin(), ring_first.end() - 1);
    for (uint32_t k = 0; k < diag.size(); ++k) {
      ring[fill[diag[k][0]]++] = {diag[k][1], n + 2 * k};
      ring[fill[diag[k][1]]++] = {diag[k][0], n + 2 * k + 1};
    }
    for (uint32_t v = 0; v < n; ++v) {
      if (ring_first[v] == ring_first[v + 1]) continue;
      ring[fill[v]++] = {nxt[v], v};
      ring[fill[v]++] = {prv[v], kNo};
      AngleLess al{P[v], acc};
      std::sort(ring.begin() + ring_first[v], ring.begin() + ring_first[v + 1],
                [&](const Slot& a, const Slot& b) { return al(P[a.nbr], P[b.nbr]); });
    }
  }
  // next(h) for h = x -> v: the out half-edge of v to the neighbour just clockwise of x.
  auto next_he = [&](uint32_t h) -> uint32_t {
    const uint32_t v = h_to(h), x = h_from(h);
    const uint32_t b = ring_first[v], e = ring_first[v + 1];
    if (b == e) return v;  // degree 2: continue along the contour
    for (uint32_t k = b; k < e; ++k) {
      if (ring[k].nbr == x) {
        const uint32_t pk = k == b ? e - 1 : k - 1;
        return ring[pk].out;
      }
    }
    return kNo;
  };
  std::vector<uint8_t> seen(H, 0);
  std::vector<uint32_t> poly, chain_sorted, stack;
  std::vector<uint8_t> on_left;
  std::vector<uint32_t> left, right;
  for (uint32_t h0 = 0; h0 < H; ++h0) {
    if (seen[h0]) continue;
    poly.clear();
    uint32_t h = h0;
    bool ok = true;
    while (!seen[h]) {
      seen[h] = 1;
      poly.push_back(h_from(h));
      h = next_he(h);
      if (h == kNo) { ok = false; break; }
    }
    if (!ok || h != h0 || poly.size() < 3) continue;
    ++st.pieces;
    // ---- the stack algorithm on one monotone piece (counter-clockwise cycle)
    const size_t m = poly.size();
    size_t itop = 0, ibot = 0;
    for (size_t k = 1; k < m; ++k) {
      if (sw.above(poly[k], poly[itop])) itop = k;
      if (sw.above(poly[ibot], poly[k])) ibot = k;
    }
    // Forward from the top runs down the left chain to the bottom; the right chain
    // comes back up. Merge both into sweep order.
    chain_sorted.clear();
    on_left.assign(m, 0);
    left.clear();
    right.clear();
    for (size_t k = itop; k != ibot; k = (k + 1) % m) left.push_back(static_cast<uint32_t>(k));
    for (size_t k = (itop + m - 1) % m; k != ibot; k = (k + m - 1) % m) right.push_back(static_cast<uint32_t>(k));
    // left[0] is the top; both lists descend; the bottom goes last.
    {
      size_t i = 0, j = 0;
      while (i < left.size() || j < right.size()) {
        if (j == right.size() || (i < left.size() && sw.above(poly[left[i]], poly[right[j]]))) {
          on_left[left[i]] = 1;
          chain_sorted.push_back(left[i++]);
        } else {
          chain_sorted.push_back(right[j++]);
        }
      }
      chain_sorted.push_back(static_cast<uint32_t>(ibot));
    }
    auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
      const int o = orient2d(P[a], P[b], P[c], acc);
      if (o > 0) out.add(a, b, c);
      else if (o < 0) out.add(a, c, b);
    };
    stack.clear();
    stack.push_back(chain_sorted[0]);
    stack.push_back(chain_sorted[1]);
    for (size_t j = 2; j + 1 < m; ++j) {
      const uint32_t uj = chain_sorted[j];
      if (on_left[uj] != on_left[stack.back()]) {
        for (size_t k = 0; k + 1 < stack.size(); ++k) emit(poly[uj], poly[stack[k]], poly[stack[k + 1]]);
        const uint32_t prevv = stack.back();
        stack.clear();
        stack.push_back(prevv);
        stack.push_back(uj);
      } else {
        uint32_t last = stack.back();
        stack.pop_back();
        while (!stack.empty()) {
          const int o = orient2d(P[poly[stack.back()]], P[poly[last]], P[poly[uj]], acc);
          if (on_left[uj] ? o <= 0 : o >= 0) break;
          emit(poly[stack.back()], poly[last], poly[uj]);
          last = stack.back();
          stack.pop_back();
        }
        stack.push_back(last);
        stack.push_back(uj);
      }
    }
    const uint32_t ub = chain_sorted[m - 1];
    for (size_t k = 0; k + 1 < stack.size(); ++k) emit(poly[ub], poly[stack[k]], poly[stack[k + 1]]);
  }
  return st;
}

}  // namespace slv::algo::gf
