// Non-extreme hull vertices, found and removed with exact predicates (flat_vertices.h).
#include "algorithms/hull/flat_vertices.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "geom/predicates_inline.h"

namespace slv::algo::hull {
namespace {

using Tri = std::array<uint32_t, 3>;
using geom::Accuracy;
constexpr uint32_t kNoTri = 0xffffffffu;

class FlatVertexRemover {
 public:
  FlatVertexRemover(const std::vector<glm::dvec3>& p, std::vector<Tri>& tris) : p_(p), tris_(tris) {}

  size_t run(const std::vector<Tri>& nbr) {
    // Gate: a vertex that is not extreme has two coplanar triangles meeting at an edge
    // of its own. One orient3d per pair of neighbouring triangles marks the ends of
    // such edges (on general input the filter answers every one, and none is marked).
    std::vector<uint8_t> marked;
    for (uint32_t t = 0; t < tris_.size(); ++t)
      for (int i = 0; i < 3; ++i) {
        const uint32_t u = nbr[t][i];
        if (u == kNoTri || u < t) continue;  // each pair once
        const Tri& T = tris_[t];
        const Tri& U = tris_[u];
        const uint32_t opp = U[0] != T[i] && U[0] != T[(i + 1) % 3] ? U[0] : U[1] != T[i] && U[1] != T[(i + 1) % 3] ? U[1] : U[2];
        if (orient(T[0], T[1], T[2], opp) != 0) continue;
        if (marked.empty()) marked.assign(p_.size(), 0);
        marked[T[i]] = marked[T[(i + 1) % 3]] = 1;
      }
    if (marked.empty()) return 0;
    build_incidence();
    // Phase 1, on the hull as Quickhull left it: which marked vertices are not extreme.
    std::vector<uint32_t> candidates;
    std::vector<uint32_t> star;
    Star s;
    for (uint32_t v = 0; v < p_.size(); ++v) {
      if (!marked[v] || inc_begin_[v] == inc_begin_[v + 1]) continue;
      star.assign(inc_.begin() + inc_begin_[v], inc_.begin() + inc_begin_[v + 1]);
      if (classify(v, star, s) != Kind::Extreme) candidates.push_back(v);
    }
    if (candidates.empty()) return 0;
    // Phase 2: remove them one by one (the stars change as neighbours go).
    alive_.assign(tris_.size(), 1);
    if (!find_inside_point()) return 0;
    size_t removed = 0;
    for (uint32_t v : candidates) removed += remove(v);
    std::vector<Tri> kept;
    kept.reserve(tris_.size());
    for (size_t t = 0; t < tris_.size(); ++t)
      if (alive_[t]) kept.push_back(tris_[t]);
    tris_.swap(kept);
    return removed;
  }

 private:
  enum class Kind { Extreme, FlatInterior, OnEdge };
  struct Star {
    std::vector<uint32_t> ring;  // u_0 .. u_{k-1}; triangle i = (v, u_i, u_{i+1})
    std::vector<uint8_t> in0;    // triangle i in the plane of triangle 0
  };

  int orient(uint32_t a, uint32_t b, uint32_t c, uint32_t d) const {
    return geom::orient3d_t<Accuracy::Float>(p_[a], p_[b], p_[c], p_[d]);
  }
  int orient_inside(uint32_t a, uint32_t b, uint32_t c) const {
    return geom::orient3d_t<Accuracy::Float>(p_[a], p_[b], p_[c], inside_);
  }
  bool collinear(uint32_t a, uint32_t b, uint32_t c) const {
    return geom::collinear3d_t<Accuracy::Float>(p_[a], p_[b], p_[c]);
  }

  void build_incidence() {
    inc_begin_.assign(p_.size() + 1, 0);
    for (const Tri& t : tris_)
      for (uint32_t v : t) ++inc_begin_[v + 1];
    for (size_t v = 0; v < p_.size(); ++v) inc_begin_[v + 1] += inc_begin_[v];
    inc_.resize(inc_begin_.back());
    std::vector<uint32_t> at(inc_begin_.begin(), inc_begin_.end() - 1);
    for (uint32_t t = 0; t < tris_.size(); ++t)
      for (uint32_t v : tris_[t]) inc_[at[v]++] = t;
  }

  // The triangles around v now (phase 2: the changed ones are in dyn_).
  std::vector<uint32_t>& current_star(uint32_t v) {
    auto it = dyn_.find(v);
    if (it != dyn_.end()) return it->second;
    std::vector<uint32_t>& s = dyn_[v];
    for (uint32_t k = inc_begin_[v]; k < inc_begin_[v + 1]; ++k)
      if (alive_[inc_[k]]) s.push_back(inc_[k]);
    return s;
  }

  // Orders the star of v into its ring and decides whether v is extreme.
  Kind classify(uint32_t v, const std::vector<uint32_t>& star, Star& s) const {
    const size_t k = star.size();
    if (k < 3) return Kind::Extreme;
    auto& link = link_;  // (a, b) of each triangle (v, a, b)
    link.clear();
    for (uint32_t t : star) {
      const Tri& T = tris_[t];
      const int r = T[0] == v ? 0 : T[1] == v ? 1 : 2;
      link.emplace_back(T[(r + 1) % 3], T[(r + 2) % 3]);
    }
    // Chained by a lookup in the links sorted by their first vertex (a vertex of high
    // degree would make a linear search per step quadratic).
    s.ring.clear();
    s.ring.push_back(link[0].first);
    uint32_t next = link[0].second;
    std::sort(link.begin(), link.end());
    for (size_t i = 1; i < k; ++i)
      if (link[i].first == link[i - 1].first) return Kind::Extreme;  // not a disk around v: leave it
    while (s.ring.size() < k) {
      s.ring.push_back(next);
      auto it = std::lower_bound(link.begin(), link.end(), std::pair{next, uint32_t(0)});
      if (it == link.end() || it->first != next) return Kind::Extreme;
      next = it->second;
    }
    if (next != s.ring[0]) return Kind::Extreme;
    const auto& u = s.ring;
    auto at = [&](size_t i) { return u[i % k]; };
    // Plane 0: that of triangle 0.
    auto& on0 = on0_;
    on0.resize(k);
    for (size_t i = 0; i < k; ++i) on0[i] = i < 2 || orient(v, u[0], u[1], u[i]) == 0;
    s.in0.assign(k, 0);
    size_t first_other = k;
    for (size_t i = 0; i < k; ++i) {
      s.in0[i] = on0[i] && on0[(i + 1) % k];
      if (!s.in0[i] && first_other == k) first_other = i;
    }
    if (first_other == k) return Kind::FlatInterior;
    // Plane 1: that of the first triangle off plane 0. Any triangle in neither: corner.
    const uint32_t b0 = at(first_other), b1 = at(first_other + 1);
    for (size_t i = 0; i < k; ++i) {
      if (s.in0[i]) continue;
      for (const uint32_t x : {at(i), at(i + 1)})
        if (x != b0 && x != b1 && orient(v, b0, b1, x) != 0) return Kind::Extreme;
    }
    // Two runs, meeting at ring vertices a (plane 0 -> 1) and b (1 -> 0).
    int runs = 0;
    uint32_t a = 0, b = 0;
    for (size_t i = 0; i < k; ++i) {
      const bool prev = s.in0[(i + k - 1) % k], cur = s.in0[i];
      if (prev && !cur) { a = u[i]; ++runs; }
      if (!prev && cur) { b = u[i]; ++runs; }
    }
    if (runs != 2 || !collinear(a, v, b)) return Kind::Extreme;
    for (int ax = 0; ax < 3; ++ax) {
      const double pa = p_[a][ax], pv = p_[v][ax], pb = p_[b][ax];
      if (pa == pb) continue;
      return (pa < pv && pv < pb) || (pb < pv && pv < pa) ? Kind::OnEdge : Kind::Extreme;
    }
    return Kind::Extreme;
  }

  // A point strictly inside the hull, for in-plane orientations: the centroid of a
  // big tetrahedron of hull vertices (checked against each plane before use).
  bool find_inside_point() {
    const Tri& t0 = tris_[0];
    const glm::dvec3 a = p_[t0[0]], b = p_[t0[1]], c = p_[t0[2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    double best = 0;
    uint32_t far = 0;
    for (const Tri& t : tris_)
      for (uint32_t x : t) {
        const double h = std::fabs(glm::dot(n, p_[x] - a));
        if (h > best) { best = h; far = x; }
      }
    if (!(best > 0)) return false;
    inside_ = (a + b + c + p_[far]) * 0.25;
    return true;
  }

  // Ear clipping of a counter-clockwise (seen from outside) planar polygon; false if
  // no ear is found (the polygon is then left alone).
  bool clip(std::vector<uint32_t> poly, std::vector<Tri>& out) const {
    while (poly.size() > 3) {
      const size_t n = poly.size();
      bool found = false;
      for (size_t i = 0; i < n && !found; ++i) {
        const uint32_t x = poly[(i + n - 1) % n], y = poly[i], z = poly[(i + 1) % n];
        if (orient_inside(x, y, z) >= 0) continue;  // not strictly convex at y
        bool empty = true;
        for (uint32_t r : poly) {
          if (r == x || r == y || r == z) continue;
          if (in_triangle(x, y, z, r)) { empty = false; break; }
        }
        if (!empty) continue;
        out.push_back({x, y, z});
        poly.erase(poly.begin() + long(i));
        found = true;
      }
      if (!found) return false;
    }
    if (poly.size() == 3) {
      if (orient_inside(poly[0], poly[1], poly[2]) >= 0) return false;
      out.push_back({poly[0], poly[1], poly[2]});
    }
    return true;
  }
  bool in_triangle(uint32_t x, uint32_t y, uint32_t z, uint32_t r) const {  // closed, in the plane
    const glm::dvec3& q = p_[r];
    return geom::orient3d_t<Accuracy::Float>(p_[x], p_[y], q, inside_) <= 0 &&
           geom::orient3d_t<Accuracy::Float>(p_[y], p_[z], q, inside_) <= 0 &&
           geom::orient3d_t<Accuracy::Float>(p_[z], p_[x], q, inside_) <= 0;
  }

  size_t remove(uint32_t v) {
    std::vector<uint32_t> star = current_star(v);
    Star s;
    const Kind kind = classify(v, star, s);
    if (kind == Kind::Extreme) return 0;
    const size_t k = s.ring.size();
    // The inside point must be strictly inside every plane involved.
    if (orient_inside(v, s.ring[0], s.ring[1]) >= 0) return 0;
    std::vector<Tri> fresh;
    if (kind == Kind::FlatInterior) {
      if (!clip(s.ring, fresh)) return 0;
    } else {
      // Each run's polygon: its ring vertices from where it starts to where it ends (v
      // lay on the straight segment that closes it).
      for (int side = 0; side < 2; ++side) {
        const bool want = side == 0;
        size_t start = 0;
        while (!(s.in0[start] == want && s.in0[(start + k - 1) % k] != want)) ++start;
        std::vector<uint32_t> poly;
        size_t i = start;
        for (; s.in0[i % k] == want; ++i) poly.push_back(s.ring[i % k]);
        poly.push_back(s.ring[i % k]);
        if (poly.size() < 3) return 0;  // (a hull triangle is never flat: not expected)
        if (side == 1) {
          size_t j = 0;
          while (s.in0[j]) ++j;
          if (orient_inside(v, s.ring[j], s.ring[(j + 1) % k]) >= 0) return 0;
        }
        if (!clip(poly, fresh)) return 0;
      }
    }
    // Commit: the star goes, the new triangles come, the incidence follows.
    for (uint32_t t : star) {
      alive_[t] = 0;
      for (uint32_t x : tris_[t]) {
        if (x == v) continue;
        auto& sx = current_star(x);
        sx.erase(std::remove(sx.begin(), sx.end(), t), sx.end());
      }
    }
    dyn_.erase(v);
    for (const Tri& t : fresh) {
      const uint32_t id = uint32_t(tris_.size());
      tris_.push_back(t);
      alive_.push_back(1);
      for (uint32_t x : t) current_star(x).push_back(id);
    }
    return 1;
  }

  const std::vector<glm::dvec3>& p_;
  std::vector<Tri>& tris_;
  std::vector<uint32_t> inc_begin_, inc_;  // the incidence of phase 1 (CSR by vertex)
  std::vector<uint8_t> alive_;
  std::unordered_map<uint32_t, std::vector<uint32_t>> dyn_;  // stars changed in phase 2
  glm::dvec3 inside_{0.0};
  mutable std::vector<std::pair<uint32_t, uint32_t>> link_;  // classify()'s scratch
  mutable std::vector<uint8_t> on0_;
};

}  // namespace

size_t remove_flat_vertices(const std::vector<glm::dvec3>& p, std::vector<Tri>& tris, const std::vector<Tri>& nbr) {
  if (tris.size() < 4 || nbr.size() != tris.size()) return 0;
  return FlatVertexRemover(p, tris).run(nbr);
}

}  // namespace slv::algo::hull
