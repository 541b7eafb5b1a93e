// Euclidean offset contours traced cell by cell through the segment Voronoi diagram.
//
// Inside the cell of a site the distance to the contours is the distance to that site,
// so the level set {distance = d} is a line parallel to a segment site or a circle
// around a (reflex) vertex site. Its pieces end where it crosses the cell's Voronoi
// edges. Along an edge the distance is convex (it has no interior maximum), so an edge
// is crossed 0, 1 or 2 times; whether each Voronoi vertex is nearer or farther than d
// is decided once from its radius, which makes the crossings of neighbouring edges
// consistent and every loop closes. Pieces are oriented with the near side on their
// right (segment direction; clockwise around a vertex), so a crossing where the
// distance grows along a half-edge is where the curve leaves that half-edge's cell.
#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "algorithms/generalface/generalface.h"

namespace slv::algo {

using glm::dvec2;

std::vector<double> offset_distances(int offsets, double offsetmin, double offsetmax) {
  std::vector<double> d;
  if (offsets <= 0) return d;
  if (offsets == 1) return {offsetmin};
  for (int i = 0; i < offsets; ++i) d.push_back(offsetmin + (offsetmax - offsetmin) * i / (offsets - 1));
  return d;
}

namespace {

struct Crossing {
  dvec2 x;
  uint32_t edge;
  bool up;  // distance increasing along half-edge 2 * edge
};

// Roots u in [0, 1] of dist(X(u)) = d along edge k, in increasing u, with their kind.
void edge_crossings(const SegmentVoronoi& vd, uint32_t k, double d, std::vector<Crossing>& out) {
  const uint32_t v0 = vd.he_from[2 * k], v1 = vd.he_from[2 * k + 1];
  const bool far0 = vd.vertex_radius[v0] >= d, far1 = vd.vertex_radius[v1] >= d;
  if (!far0 && !far1) return;
  const VoronoiSite& s0 = vd.sites[vd.he_site[2 * k]];
  const VoronoiSite& s1 = vd.sites[vd.he_site[2 * k + 1]];
  const VoronoiSite* pt = !s0.is_segment ? &s0 : (!s1.is_segment ? &s1 : nullptr);
  const VoronoiSite* sg = s0.is_segment ? &s0 : &s1;
  const dvec2 X0 = vd.vertex_pos[v0], X1 = vd.vertex_pos[v1];
  // Express the edge as X(u) and dist(u) - d as a quadratic A u^2 + B u + C (linear
  // cases: A = 0), with u in [0, 1]; a parabola uses the foot parameter instead.
  double A = 0, B = 0, C = 0;
  auto point_on = [&](double u) -> dvec2 { return X0 + u * (X1 - X0); };
  dvec2 pa(0), dir(0), nrm(0);
  double t0 = 0, t1 = 0;
  const bool curved = vd.edge_curved[k] != 0;
  if (curved) {
    // Parabola with focus p and directrix the segment line: in the segment's frame
    // h(t) = ((t - tp)^2 + hp^2) / (2 hp) is the distance at foot t.
    pa = sg->a;
    dir = glm::normalize(sg->b - sg->a);
    nrm = dvec2(-dir.y, dir.x);
    const double tp = glm::dot(pt->a - pa, dir), hp = glm::dot(pt->a - pa, nrm);
    t0 = glm::dot(X0 - pa, dir);
    t1 = glm::dot(X1 - pa, dir);
    // h(t(u)) - d with t = t0 + u (t1 - t0).
    const double dt = t1 - t0, e0 = t0 - tp;
    A = dt * dt / (2 * hp);
    B = 2 * e0 * dt / (2 * hp);
    C = (e0 * e0 + hp * hp) / (2 * hp) - d;
  } else if (pt) {
    const dvec2 D = X1 - X0, W = X0 - pt->a;
    // |X - p|^2 - d^2: same roots as |X - p| - d, same sign.
    A = glm::dot(D, D);
    B = 2 * glm::dot(D, W);
    C = glm::dot(W, W) - d * d;
  } else {
    const dvec2 dd = glm::normalize(sg->b - sg->a);
    const dvec2 nn(-dd.y, dd.x);
    const double h0 = glm::dot(X0 - sg->a, nn), h1 = glm::dot(X1 - sg->a, nn);
    A = 0;
    B = h1 - h0;
    C = h0 - d;
  }
  auto position = [&](double u) -> dvec2 {
    if (!curved) return point_on(u);
    const double t = t0 + u * (t1 - t0);
    const double tp = glm::dot(pt->a - pa, dir), hp = glm::dot(pt->a - pa, nrm);
    return pa + t * dir + ((t - tp) * (t - tp) + hp * hp) / (2 * hp) * nrm;
  };
  double r1 = -1, r2 = -1;  // roots, r1 <= r2 (quadratic) or r1 only (linear)
  bool two = false;
  if (A != 0) {
    const double disc = B * B - 4 * A * C;
    const double s = std::sqrt(std::max(disc, 0.0));
    // Numerically stable pair of roots.
    const double qq = -0.5 * (B + std::copysign(s, B));
    double ra = qq / A, rb = qq != 0 ? C / qq : ra;
    if (ra > rb) std::swap(ra, rb);
    r1 = ra;
    r2 = rb;
    two = disc > 0;
  } else if (B != 0) {
    r1 = r2 = -C / B;
  }
  auto clamp01 = [](double u) { return std::clamp(u, 0.0, 1.0); };
  if (far0 != far1) {
    // One crossing: upward (near -> far) at the larger root, downward at the smaller.
    const bool up = far1;
    double u = A != 0 ? (up ? r2 : r1) : r1;
    if (!(u == u)) u = up ? 0.0 : 1.0;
    u = clamp01(u);
    out.push_back({position(u), k, up});
  } else if (A != 0 && two && r1 > 0 && r2 < 1 && r1 < r2) {
    // Both ends far: the edge dips below d between the roots (convex distance).
    out.push_back({position(r1), k, false});
    out.push_back({position(r2), k, true});
  }
}

struct CellCrossing {
  double key;   // position along the level curve in its direction
  uint32_t id;  // crossing id
  bool enter;
};

}  // namespace

std::vector<OffsetContour> offset_contours(const SegmentVoronoi& vd, double d, double tol,
                                           std::string* warning, OffsetStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<OffsetContour> loops;
  if (stats) ++stats->traces;
  if (!(d > 0)) {
    if (warning)
      *warning = d == 0 ? "generalface: offset distance 0 is the contour itself; no offset drawn"
                        : "generalface: negative (outward) offsets are not supported; no offset drawn";
    return loops;
  }
  if (!(tol > 0)) tol = vd.tolerance > 0 ? vd.tolerance : 1e-3 * d;
  std::vector<Crossing> xs;
  for (uint32_t k = 0; k < vd.edge_count(); ++k) edge_crossings(vd, k, d, xs);
  if (xs.empty()) { if (stats) stats->last_ms = 0; return loops; }

  // Per cell: crossings on its half-edges, keyed along the curve.
  std::vector<std::vector<CellCrossing>> cell(vd.sites.size());
  for (uint32_t i = 0; i < xs.size(); ++i) {
    const Crossing& c = xs[i];
    for (int side = 0; side < 2; ++side) {
      const uint32_t s = vd.he_site[2 * c.edge + side];
      const VoronoiSite& site = vd.sites[s];
      // Along half-edge 2k the curve exits the cell where the distance rises.
      const bool enter = side == 0 ? !c.up : c.up;
      double key;
      if (site.is_segment) key = glm::dot(c.x - site.a, site.b - site.a);
      else key = -std::atan2(c.x.y - site.a.y, c.x.x - site.a.x);  // clockwise
      cell[s].push_back({key, i, enter});
    }
  }
  // Pieces: from each enter crossing to the next exit crossing along the curve.
  std::vector<uint32_t> piece_to(xs.size(), 0xffffffffu), piece_site(xs.size(), 0);
  for (uint32_t s = 0; s < cell.size(); ++s) {
    auto& cc = cell[s];
    if (cc.empty()) continue;
    std::sort(cc.begin(), cc.end(), [](const CellCrossing& a, const CellCrossing& b) {
      return a.key < b.key || (a.key == b.key && !a.enter && b.enter);
    });
    const bool cyclic = !vd.sites[s].is_segment;
    const size_t m = cc.size();
    for (size_t i = 0; i < m; ++i) {
      if (!cc[i].enter) continue;
      // The exit with the smallest key >= this one (wrapping around for circles).
      size_t best = m;
      for (size_t j = 1; j <= m && best == m; ++j) {
        const size_t k = (i + j) % m;
        if (!cyclic && k <= i) break;
        if (!cc[k].enter) best = k;
      }
      // A zero-length piece: an exit at exactly the same key sorts before the enter.
      if (i > 0 && !cc[i - 1].enter && cc[i - 1].key == cc[i].key) best = i - 1;
      if (best == m) continue;
      piece_to[cc[i].id] = cc[best].id;
      piece_site[cc[i].id] = s;
    }
  }
  // Chain the pieces into loops.
  std::vector<uint8_t> used(xs.size(), 0);
  size_t broken = 0;
  for (uint32_t start = 0; start < xs.size(); ++start) {
    if (used[start] || piece_to[start] == 0xffffffffu) continue;
    OffsetContour loop;
    uint32_t c = start;
    bool closed = false;
    for (size_t guard = 0; guard <= xs.size(); ++guard) {
      used[c] = 1;
      const uint32_t to = piece_to[c];
      if (to == 0xffffffffu) break;
      const VoronoiSite& site = vd.sites[piece_site[c]];
      const dvec2 a = xs[c].x, b = xs[to].x;
      loop.points.push_back(a);
      if (!site.is_segment) {
        // Clockwise arc around the vertex from a to b, chord error <= tol.
        const double th0 = std::atan2(a.y - site.a.y, a.x - site.a.x);
        double th1 = std::atan2(b.y - site.a.y, b.x - site.a.x);
        double sweep = th0 - th1;  // clockwise angle
        while (sweep < 0) sweep += 2 * M_PI;
        while (sweep >= 2 * M_PI) sweep -= 2 * M_PI;
        const double step = tol < d ? 2 * std::acos(1 - tol / d) : M_PI / 2;
        const int n = std::max(1, static_cast<int>(std::ceil(sweep / step)));
        for (int i = 1; i < n; ++i) {
          const double th = th0 - sweep * i / n;
          loop.points.push_back(site.a + d * dvec2(std::cos(th), std::sin(th)));
        }
      }
      if (to == start) { closed = true; break; }
      if (used[to]) break;
      c = to;
    }
    if (!closed) { ++broken; continue; }
    // Drop repeated points (pieces of zero length at Voronoi vertices).
    std::vector<dvec2> pts;
    for (const dvec2& p : loop.points) if (pts.empty() || glm::length(p - pts.back()) > 1e-15 * (1 + std::abs(d))) pts.push_back(p);
    while (pts.size() > 1 && glm::length(pts.front() - pts.back()) <= 1e-15 * (1 + std::abs(d))) pts.pop_back();
    if (pts.size() < 2) continue;
    double area = 0;
    for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) area += pts[j].x * pts[i].y - pts[i].x * pts[j].y;
    loop.points = std::move(pts);
    loop.around_hole = area < 0;
    loops.push_back(std::move(loop));
  }
  if (broken && warning) *warning = "generalface: " + std::to_string(broken) + " offset piece chain(s) did not close";
  if (stats) stats->last_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return loops;
}

}  // namespace slv::algo

namespace slv::algo {

const SegmentVoronoi& OffsetCache::diagram(const GeneralFaceInput& in, double tol) {
  const bool same = valid_ && tol == tol_ && in.accuracy == acc_ && in.outer == outer_ && in.contours == contours_;
  if (!same) {
    vd_ = segment_voronoi(in, tol);
    outer_ = in.outer;
    contours_ = in.contours;
    acc_ = in.accuracy;
    tol_ = tol;
    valid_ = true;
    ++builds_;
  }
  return vd_;
}

std::vector<std::vector<OffsetContour>> OffsetCache::offsets(int n, double offsetmin, double offsetmax,
                                                             double tol, std::vector<std::string>* warnings) {
  std::vector<std::vector<OffsetContour>> sets;
  if (!valid_) return sets;
  for (double d : offset_distances(n, offsetmin, offsetmax)) {
    std::string w;
    sets.push_back(offset_contours(vd_, d, tol, &w, &stats_));
    if (!w.empty() && warnings) warnings->push_back(w);
  }
  return sets;
}

}  // namespace slv::algo
