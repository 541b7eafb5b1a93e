// Triangle adjacency, constraint marking, Lawson flips and conversion to quad-edge.
#include "algorithms/generalface/tri2.h"

#include <algorithm>
#include <cmath>

namespace slv::algo::gf {

namespace {
// Half-edge records h = 3 t + i bucketed by origin vertex (counting sort).
struct ByOrigin {
  std::vector<uint32_t> first, rec;
  ByOrigin(const Tri2& T, size_t nverts) : first(nverts + 1, 0), rec(T.v.size() * 3) {
    for (const auto& t : T.v) for (uint32_t a : t) ++first[a + 1];
    for (size_t i = 0; i < nverts; ++i) first[i + 1] += first[i];
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    for (uint32_t t = 0; t < T.v.size(); ++t)
      for (uint32_t i = 0; i < 3; ++i) rec[fill[T.v[t][i]]++] = 3 * t + i;
  }
  // The half-edge a -> b, or kNo.
  uint32_t find(const Tri2& T, uint32_t a, uint32_t b) const {
    for (uint32_t k = first[a]; k < first[a + 1]; ++k) {
      const uint32_t h = rec[k];
      if (T.v[h / 3][(h % 3 + 1) % 3] == b) return h;
    }
    return kNo;
  }
};
}  // namespace

void Tri2::build_adjacency(size_t nverts) {
  nb.assign(v.size(), {kNo, kNo, kNo});
  con.assign(v.size(), {0, 0, 0});
  ByOrigin by(*this, nverts);
  for (uint32_t t = 0; t < v.size(); ++t) {
    for (int i = 0; i < 3; ++i) {
      if (nb[t][i] != kNo) continue;
      const uint32_t h = by.find(*this, v[t][(i + 1) % 3], v[t][i]);
      if (h == kNo) continue;
      nb[t][i] = h / 3;
      nb[h / 3][h % 3] = t;
    }
  }
}

size_t Tri2::mark_constraints(size_t nverts, const std::vector<std::array<uint32_t, 2>>& edges) {
  ByOrigin by(*this, nverts);
  size_t missing = 0;
  for (const auto& e : edges) {
    uint32_t h = by.find(*this, e[0], e[1]);
    const uint32_t g = by.find(*this, e[1], e[0]);
    if (h == kNo && g == kNo) { ++missing; continue; }
    if (h != kNo) con[h / 3][h % 3] = 1;
    if (g != kNo) con[g / 3][g % 3] = 1;
  }
  return missing;
}

void Tri2::flip(uint32_t t, int i) {
  const uint32_t u = nb[t][i];
  const uint32_t a = v[t][i], b = v[t][(i + 1) % 3], c = v[t][(i + 2) % 3];
  int j = 0;
  while (v[u][j] != b) ++j;  // in u the edge runs b -> a
  const uint32_t d = v[u][(j + 2) % 3];
  const uint32_t n_bc = nb[t][(i + 1) % 3], n_ca = nb[t][(i + 2) % 3];
  const uint32_t n_ad = nb[u][(j + 1) % 3], n_db = nb[u][(j + 2) % 3];
  const uint8_t c_bc = con[t][(i + 1) % 3], c_ca = con[t][(i + 2) % 3];
  const uint8_t c_ad = con[u][(j + 1) % 3], c_db = con[u][(j + 2) % 3];
  // t = (a, d, c), u = (d, b, c): edges (a,d) (d,c) (c,a) and (d,b) (b,c) (c,d).
  v[t] = {a, d, c};
  nb[t] = {n_ad, u, n_ca};
  con[t] = {c_ad, 0, c_ca};
  v[u] = {d, b, c};
  nb[u] = {n_db, n_bc, t};
  con[u] = {c_db, c_bc, 0};
  auto repoint = [&](uint32_t n, uint32_t from, uint32_t to) {
    if (n == kNo) return;
    for (int k = 0; k < 3; ++k) if (nb[n][k] == from) { nb[n][k] = to; return; }
  };
  repoint(n_ad, u, t);
  repoint(n_bc, t, u);
}

size_t Tri2::make_delaunay(const std::vector<glm::dvec2>& p, geom::Accuracy acc, bool* converged) {
  std::vector<uint32_t> stack;  // half-edge records 3 t + i
  stack.reserve(v.size() * 3);
  for (uint32_t t = 0; t < v.size(); ++t)
    for (uint32_t i = 0; i < 3; ++i)
      if (nb[t][i] != kNo && !con[t][i] && t < nb[t][i]) stack.push_back(3 * t + i);
  size_t flips = 0;
  // Exact predicates terminate (each flip raises the sorted angle vector); naive
  // floating point may cycle on near-cocircular points, hence the cap.
  const size_t cap = 64 * v.size() + 100000;
  *converged = true;
  while (!stack.empty()) {
    const uint32_t h = stack.back();
    stack.pop_back();
    const uint32_t t = h / 3;
    const int i = static_cast<int>(h % 3);
    const uint32_t u = nb[t][i];
    if (u == kNo || con[t][i]) continue;
    const uint32_t a = v[t][i], b = v[t][(i + 1) % 3], c = v[t][(i + 2) % 3];
    int j = 0;
    while (j < 3 && v[u][j] != b) ++j;
    if (j == 3) continue;
    const uint32_t d = v[u][(j + 2) % 3];
    if (geom::incircle(p[a], p[b], p[c], p[d], acc) <= 0) continue;
    // Only strictly convex quadrilaterals can be flipped (guaranteed with exact
    // predicates; checked so naive arithmetic cannot fold the mesh).
    if (geom::orient2d(p[c], p[a], p[d], acc) <= 0 || geom::orient2d(p[d], p[b], p[c], acc) <= 0) continue;
    if (++flips > cap) { *converged = false; break; }
    flip(t, i);
    // t = (a, d, c): edges 0 (a,d) and 2 (c,a); u = (d, b, c): edges 0 (d,b), 1 (b,c).
    stack.push_back(3 * t + 0);
    stack.push_back(3 * t + 2);
    stack.push_back(3 * u + 0);
    stack.push_back(3 * u + 1);
  }
  return flips;
}

void tri2_to_mesh(const Tri2& T, const std::vector<glm::dvec2>& pts2,
                  const std::vector<glm::dvec3>& pts3, qe::Mesh& out) {
  out.clear();
  const size_t n = pts3.size();
  out.reserve(n, T.size() * 3 / 2 + n, T.size() + 8);
  for (const glm::dvec3& p : pts3) out.add_vertex(p);
  // One quad-edge record per triangulation edge; E[h] is the quarter-edge along h.
  std::vector<qe::QEdge> E(T.size() * 3, qe::kNone);
  for (uint32_t t = 0; t < T.size(); ++t) {
    for (uint32_t i = 0; i < 3; ++i) {
      if (E[3 * t + i] != qe::kNone) continue;
      const qe::QEdge e = out.make_edge();
      out.set_org(e, T.v[t][i]);
      out.set_dest(e, T.v[t][(i + 1) % 3]);
      E[3 * t + i] = e;
      const uint32_t u = T.nb[t][i];
      if (u != kNo) {
        for (uint32_t j = 0; j < 3; ++j)
          if (T.v[u][j] == T.v[t][(i + 1) % 3] && T.v[u][(j + 1) % 3] == T.v[t][i]) E[3 * u + j] = qe::sym(e);
      }
    }
  }
  // Vertex rings. Around v, the out-edge h = (t, i) is followed counter-clockwise by
  // v -> v[t][i+2], the reverse of the record (t, i+2). Fans end at boundary edges;
  // a vertex shared by several fans (contours touching there) orders them by angle.
  ByOrigin by(T, n);
  // Fans of one vertex as ranges of a shared buffer (no allocation per vertex).
  struct Fan { uint32_t begin, end; double angle; };
  std::vector<qe::QEdge> buf, ring;
  std::vector<Fan> fans;
  for (uint32_t a = 0; a < n; ++a) {
    if (by.first[a] == by.first[a + 1]) continue;
    buf.clear();
    fans.clear();
    auto walk = [&](uint32_t h0) {
      Fan f{static_cast<uint32_t>(buf.size()), 0, 0.0};
      uint32_t h = h0;
      for (;;) {
        const uint32_t t = h / 3, i = h % 3;
        buf.push_back(E[h]);
        // The next out-edge counter-clockwise: a -> v[t][i+2], across which lies u.
        const uint32_t u = T.nb[t][(i + 2) % 3];
        if (u == kNo) { buf.push_back(qe::sym(E[3 * t + (i + 2) % 3])); break; }
        uint32_t j = 0;
        while (T.v[u][j] != a) ++j;
        h = 3 * u + j;
        if (h == h0) break;
      }
      f.end = static_cast<uint32_t>(buf.size());
      const glm::dvec2 d = pts2[out.dest(buf[f.begin])] - pts2[a];
      f.angle = std::atan2(d.y, d.x);
      fans.push_back(f);
    };
    // Fans start at out-edges with no triangle on their right (boundary vertices; a
    // vertex where contours touch has several); an interior vertex has one closed fan.
    for (uint32_t k = by.first[a]; k < by.first[a + 1]; ++k) {
      const uint32_t h = by.rec[k];
      if (T.nb[h / 3][h % 3] == kNo) walk(h);
    }
    if (fans.empty()) walk(by.rec[by.first[a]]);
    const qe::QEdge* order = buf.data();
    size_t count = buf.size();
    if (fans.size() > 1) {
      std::sort(fans.begin(), fans.end(), [](const Fan& x, const Fan& y) { return x.angle < y.angle; });
      ring.clear();
      for (const Fan& f : fans) ring.insert(ring.end(), buf.begin() + f.begin, buf.begin() + f.end);
      order = ring.data();
      count = ring.size();
    }
    for (size_t k = 0; k + 1 < count; ++k) out.splice(order[k], order[k + 1]);
  }
  // Faces: one facet per triangle, then the remaining Lnext orbits are holes.
  std::vector<uint8_t> has_left(out.edge_capacity() * 4, 0);
  for (uint32_t t = 0; t < T.size(); ++t) {
    const qe::Index f = out.add_face(false);
    for (uint32_t i = 0; i < 3; ++i) { out.set_left(E[3 * t + i], f); has_left[E[3 * t + i]] = 1; }
  }
  for (qe::Index ed = 0; ed < out.edge_capacity(); ++ed) {
    if (!out.edge_alive(ed)) continue;
    for (qe::QEdge e : {qe::primal(ed), qe::sym(qe::primal(ed))}) {
      if (has_left[e]) continue;
      const qe::Index f = out.add_face(true);
      qe::QEdge x = e;
      do { out.set_left(x, f); has_left[x] = 1; x = out.lnext(x); } while (x != e);
    }
  }
}

}  // namespace slv::algo::gf
