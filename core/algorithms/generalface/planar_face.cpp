// Preparing a generalface: plane fit, cleaning, crossing check, nesting and orientation.
#include "algorithms/generalface/planar_face.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace slv::algo::gf {

using geom::orient2d;
using glm::dvec2;
using glm::dvec3;

std::string fmt_point(dvec2 p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.17g %.17g)", p.x, p.y);
  return buf;
}

static std::string contour_name(int c) {
  return c == 0 ? std::string("the outer contour") : "contour " + std::to_string(c);
}

int PlanarFace::contour_of(uint32_t i) const {
  auto it = std::upper_bound(start.begin(), start.end(), i);
  return static_cast<int>(it - start.begin()) - 1;
}

namespace {

struct Loop {
  int source = 0;
  std::vector<dvec2> p;
  std::vector<uint32_t> idx;  // index of each point in its input contour
};

// Newell's normal: robust for non-planar and non-convex polygons.
dvec3 newell_normal(const std::vector<dvec3>& c) {
  dvec3 n(0);
  for (size_t i = 0; i < c.size(); ++i) {
    const dvec3& a = c[i];
    const dvec3& b = c[(i + 1) % c.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

double signed_area(const std::vector<dvec2>& p) {
  double a = 0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += p[j].x * p[i].y - p[i].x * p[j].y;
  return 0.5 * a;
}

// Removes repeated consecutive points and zero-area spikes (a vertex where the contour
// turns back on itself) until none is left; returns how many points were removed.
size_t clean_loop(Loop& l, geom::Accuracy acc) {
  // Fast path: nothing to remove (the common case) costs one pass and no copies.
  {
    bool dirty = false;
    const size_t m = l.p.size();
    for (size_t j = 0; j < m && !dirty && m >= 3; ++j) {
      const dvec2& a = l.p[(j + m - 1) % m];
      const dvec2& b = l.p[j];
      const dvec2& c = l.p[(j + 1) % m];
      dirty = a == b || (orient2d(a, b, c, acc) == 0 && glm::dot(a - b, c - b) > 0);
    }
    if (!dirty) return 0;
  }
  size_t removed = 0;
  bool changed = true;
  while (changed && l.p.size() >= 3) {
    changed = false;
    std::vector<size_t> keep;
    keep.reserve(l.p.size());
    for (size_t i = 0; i < l.p.size(); ++i) {
      // Compare against the last kept point so runs of duplicates collapse at once.
      if (!keep.empty() && l.p[keep.back()] == l.p[i]) { ++removed; changed = true; continue; }
      keep.push_back(i);
    }
    while (keep.size() > 1 && l.p[keep.back()] == l.p[keep.front()]) { keep.pop_back(); ++removed; changed = true; }
    // Spikes: prev, cur, next collinear with next back towards prev.
    std::vector<size_t> k2;
    const size_t m = keep.size();
    if (m >= 3) {
      std::vector<uint8_t> drop(m, 0);
      for (size_t j = 0; j < m; ++j) {
        const dvec2& a = l.p[keep[(j + m - 1) % m]];
        const dvec2& b = l.p[keep[j]];
        const dvec2& c = l.p[keep[(j + 1) % m]];
        if (orient2d(a, b, c, acc) == 0 && glm::dot(a - b, c - b) > 0 &&
            !(j > 0 && drop[j - 1])) {
          drop[j] = 1;
        }
      }
      for (size_t j = 0; j < m; ++j) {
        if (drop[j]) { ++removed; changed = true; } else k2.push_back(keep[j]);
      }
    } else {
      k2 = keep;
    }
    Loop out;
    out.source = l.source;
    for (size_t i : k2) { out.p.push_back(l.p[i]); out.idx.push_back(l.idx[i]); }
    l = std::move(out);
  }
  return removed;
}

struct Seg { uint32_t a, b; };

// Exact segment test. Returns 0: disjoint (or only a shared endpoint); 1: a crossing
// or a touching; the point is returned in *at.
int segments_meet(dvec2 p1, dvec2 p2, dvec2 q1, dvec2 q2, geom::Accuracy acc, dvec2* at) {
  auto on_seg = [](dvec2 a, dvec2 b, dvec2 p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
           std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
  };
  const int o1 = orient2d(p1, p2, q1, acc), o2 = orient2d(p1, p2, q2, acc);
  const int o3 = orient2d(q1, q2, p1, acc), o4 = orient2d(q1, q2, p2, acc);
  const bool share = p1 == q1 || p1 == q2 || p2 == q1 || p2 == q2;
  if (o1 * o2 < 0 && o3 * o4 < 0) {
    const dvec2 r = p2 - p1, s = q2 - q1;
    const double t = ((q1.x - p1.x) * s.y - (q1.y - p1.y) * s.x) / (r.x * s.y - r.y * s.x);
    *at = p1 + t * r;
    return 1;
  }
  // Touching: an endpoint lies on the other segment (not merely a shared endpoint).
  struct C { int o; dvec2 a, b, p; };
  const C cs[4] = {{o1, p1, p2, q1}, {o2, p1, p2, q2}, {o3, q1, q2, p1}, {o4, q1, q2, p2}};
  for (const C& c : cs) {
    if (c.o != 0 || !on_seg(c.a, c.b, c.p)) continue;
    // A shared endpoint is a problem only when the segments overlap (checked below).
    if (share && (c.p == c.a || c.p == c.b)) continue;
    *at = c.p;
    return 1;
  }
  if (share && o1 == 0 && o2 == 0) {
    // Collinear segments with a common endpoint: overlap iff they leave it the same way.
    dvec2 c = (p1 == q1 || p1 == q2) ? p1 : p2;
    dvec2 pa = c == p1 ? p2 : p1, qa = c == q1 ? q2 : q1;
    if (glm::dot(pa - c, qa - c) > 0) { *at = c; return 1; }
  }
  return 0;
}

// Point strictly inside a closed loop (crossing number with exact side tests)?
bool inside_loop(const std::vector<dvec2>& poly, dvec2 p, geom::Accuracy acc) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const dvec2& a = poly[j];
    const dvec2& b = poly[i];
    if ((a.y > p.y) != (b.y > p.y)) {
      // Does the edge cross the ray to +x? Orientation of (lower, upper, p) > 0 means p is left.
      const int o = a.y < b.y ? orient2d(a, b, p, acc) : orient2d(b, a, p, acc);
      if (o > 0) in = !in;
    }
  }
  return in;
}

}  // namespace

bool prepare_face(const GeneralFaceInput& in, const PrepareOptions& opt, PlanarFace& face,
                  std::vector<std::string>& warnings, std::vector<std::string>& errors) {
  face = PlanarFace{};
  face.acc = in.accuracy;
  const geom::Accuracy acc = in.accuracy;
  if (in.outer.size() < 3) {
    errors.push_back("generalface: the outer contour needs at least 3 points, got " +
                     std::to_string(in.outer.size()));
    return false;
  }
  for (size_t c = 0; c <= in.contours.size(); ++c) {
    const auto& src = c == 0 ? in.outer : in.contours[c - 1];
    for (const dvec3& p : src) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        errors.push_back("generalface: " + contour_name(static_cast<int>(c)) +
                         " has a point that is not a finite number");
        return false;
      }
    }
  }

  // ---- the plane: identity when the outer contour lies in an XY plane, so 2D input
  // stays bit-exact; otherwise the Newell normal through the outer contour's centroid.
  const dvec3 nn = newell_normal(in.outer);
  const double nlen = glm::length(nn);
  if (!(nlen > 0)) {
    errors.push_back("generalface: the outer contour has zero area (all points collinear)");
    return false;
  }
  bool identity = nn.x == 0 && nn.y == 0;
  if (identity) {
    // Still planar only if every outer point has the same z.
    for (const dvec3& p : in.outer) identity = identity && p.z == in.outer[0].z;
  }
  dvec3 lo(1e300), hi(-1e300);
  for (size_t c = 0; c <= in.contours.size(); ++c)
    for (const dvec3& p : (c == 0 ? in.outer : in.contours[c - 1])) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  const double diag = glm::length(hi - lo);
  if (identity) {
    face.origin = dvec3(0, 0, in.outer[0].z);
  } else {
    face.n = nn / nlen;
    dvec3 o(0);
    for (const dvec3& p : in.outer) o += p;
    face.origin = o / double(in.outer.size());
    const dvec3 helper = std::abs(face.n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    face.u = glm::normalize(glm::cross(helper, face.n));
    face.v = glm::cross(face.n, face.u);
  }
  size_t off_plane = 0;
  double worst = 0;
  std::vector<Loop> loops;
  for (size_t c = 0; c <= in.contours.size(); ++c) {
    const auto& src = c == 0 ? in.outer : in.contours[c - 1];
    Loop l;
    l.source = static_cast<int>(c);
    l.p.reserve(src.size());
    l.idx.reserve(src.size());
    for (size_t i = 0; i < src.size(); ++i) {
      const dvec3 q = src[i] - face.origin;
      const double h = identity ? q.z : glm::dot(q, face.n);
      if (std::abs(h) > in.plane_tolerance * std::max(diag, 1e-300)) { ++off_plane; worst = std::max(worst, std::abs(h)); }
      l.p.push_back(identity ? dvec2(src[i].x, src[i].y) : dvec2(glm::dot(q, face.u), glm::dot(q, face.v)));
      l.idx.push_back(static_cast<uint32_t>(i));
    }
    loops.push_back(std::move(l));
  }
  if (off_plane) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "generalface: %zu point(s) lie off the outer contour's plane "
                  "(farthest %.3g); they are projected onto it", off_plane, worst);
    warnings.push_back(buf);
  }

  // ---- cleaning
  std::vector<Loop> kept;
  for (Loop& l : loops) {
    const size_t before = l.p.size();
    const size_t r = clean_loop(l, acc);
    face.removed_points += r;
    if (r) {
      warnings.push_back("generalface: " + contour_name(l.source) + ": removed " + std::to_string(r) +
                         " repeated point(s) or zero-area spike(s)");
    }
    if (l.p.size() < 3 || signed_area(l.p) == 0) {
      if (l.source == 0) {
        errors.push_back("generalface: the outer contour encloses no area after removing "
                         "repeated points and spikes (" + std::to_string(before) + " points)");
        return false;
      }
      warnings.push_back("generalface: " + contour_name(l.source) + " encloses no area; ignored");
      continue;
    }
    kept.push_back(std::move(l));
  }

  // ---- crossings and touching, bucketed on a uniform grid (about one segment a cell)
  std::vector<dvec2> P;
  std::vector<int> owner;  // loop of each point
  std::vector<Seg> segs;
  std::vector<uint32_t> prevpt;  // previous point of each point in its contour
  {
    size_t total = 0;
    for (const Loop& l : kept) total += l.p.size();
    P.reserve(total);
    owner.reserve(total);
    segs.reserve(total);
    prevpt.reserve(total);
    face.pts.reserve(total);
    face.pts3.reserve(total);
    face.source_index.reserve(total);
  }
  for (size_t k = 0; k < kept.size(); ++k) {
    const uint32_t s0 = static_cast<uint32_t>(P.size());
    const uint32_t m = static_cast<uint32_t>(kept[k].p.size());
    for (uint32_t i = 0; i < m; ++i) {
      P.push_back(kept[k].p[i]);
      owner.push_back(static_cast<int>(k));
      segs.push_back({s0 + i, s0 + (i + 1) % m});
      prevpt.push_back(s0 + (i + m - 1) % m);
    }
  }
  {
    // Repeated points: inside one contour a self-touching (error); across two contours
    // a shared vertex (allowed only where the caller handles it).
    struct Key { double x, y; uint32_t i; };
    std::vector<Key> keys(P.size());
    for (uint32_t i = 0; i < P.size(); ++i) keys[i] = {P[i].x, P[i].y, i};
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
      return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.i < b.i)));
    });
    std::vector<uint32_t> ord(P.size());
    for (size_t k = 0; k < keys.size(); ++k) ord[k] = keys[k].i;
    for (size_t k = 1; k < ord.size(); ++k) {
      const uint32_t first = ord[k - 1], i = ord[k];
      if (P[first] != P[i]) continue;
      const int a = kept[owner[first]].source, b = kept[owner[i]].source;
      if (a == b) {
        errors.push_back("generalface: " + contour_name(a) + " touches itself at " + fmt_point(P[i]));
        return false;
      }
      if (!opt.allow_shared_vertices) {
        errors.push_back("generalface: " + contour_name(a) + " and " + contour_name(b) +
                         " touch at the vertex " + fmt_point(P[i]));
        return false;
      }
      face.shared_vertices = true;
    }
  }
  dvec2 plo(1e300), phi(-1e300);
  for (const dvec2& p : P) { plo = glm::min(plo, p); phi = glm::max(phi, p); }
  // About one cell per segment on each axis pair: G^2 ~ 2 n cells.
  const size_t G = std::clamp<size_t>(static_cast<size_t>(std::sqrt(2.0 * double(segs.size()))), 1, 4096);
  const dvec2 ext = glm::max(phi - plo, dvec2(1e-300));
  auto cell = [&](double v, double lo0, double e) {
    return std::min<size_t>(G - 1, static_cast<size_t>(std::max(0.0, (v - lo0) / e * double(G))));
  };
  std::vector<uint32_t> count(G * G + 1, 0);
  // The cells a segment passes through, column by column (its y-range within each
  // column, widened by a millionth of a cell against rounding): about as many cells as
  // the segment is long, where its bounding box could cover the whole grid.
  const double cw = ext.x / double(G), chh = ext.y / double(G);
  auto for_cells = [&](const Seg& s, auto&& f) {
    const dvec2 a = P[s.a], b = P[s.b];
    const double minx = std::min(a.x, b.x), maxx = std::max(a.x, b.x);
    const size_t x0 = cell(minx, plo.x, ext.x), x1 = cell(maxx, plo.x, ext.x);
    const double eps = 1e-6 * chh;
    for (size_t x = x0; x <= x1; ++x) {
      double ya, yb;
      if (x0 == x1 || a.x == b.x) {
        ya = std::min(a.y, b.y);
        yb = std::max(a.y, b.y);
      } else {
        const double xa = std::max(minx, plo.x + double(x) * cw), xb = std::min(maxx, plo.x + double(x + 1) * cw);
        const double t = (b.y - a.y) / (b.x - a.x);
        ya = a.y + (xa - a.x) * t;
        yb = a.y + (xb - a.x) * t;
        if (ya > yb) std::swap(ya, yb);
        ya = std::max(ya, std::min(a.y, b.y));
        yb = std::min(yb, std::max(a.y, b.y));
      }
      const size_t y0 = cell(ya - eps, plo.y, ext.y), y1 = cell(yb + eps, plo.y, ext.y);
      for (size_t y = y0; y <= y1; ++y) f(y * G + x);
    }
  };
  for (const Seg& s : segs) for_cells(s, [&](size_t c) { ++count[c + 1]; });
  for (size_t c = 0; c < G * G; ++c) count[c + 1] += count[c];
  std::vector<uint32_t> bucket(count.back());
  {
    std::vector<uint32_t> fill(count.begin(), count.end() - 1);
    for (uint32_t si = 0; si < segs.size(); ++si) for_cells(segs[si], [&](size_t c) { bucket[fill[c]++] = si; });
  }
  for (size_t c = 0; c < G * G; ++c) {
    for (uint32_t i = count[c]; i < count[c + 1]; ++i) {
      for (uint32_t j = i + 1; j < count[c + 1]; ++j) {
        const Seg& s = segs[bucket[i]];
        const Seg& t = segs[bucket[j]];
        // Consecutive segments of one contour meet at their common vertex (spikes,
        // the only way they could overlap, were removed above).
        if (s.a == t.b || s.b == t.a) continue;
        // Disjoint bounding boxes cannot meet: most pairs stop here.
        const dvec2 sa = P[s.a], sb = P[s.b], ta = P[t.a], tb = P[t.b];
        if (std::max(sa.x, sb.x) < std::min(ta.x, tb.x) || std::max(ta.x, tb.x) < std::min(sa.x, sb.x) ||
            std::max(sa.y, sb.y) < std::min(ta.y, tb.y) || std::max(ta.y, tb.y) < std::min(sa.y, sb.y))
          continue;
        dvec2 at;
        if (segments_meet(P[s.a], P[s.b], P[t.a], P[t.b], acc, &at)) {
          const int a = kept[owner[s.a]].source, b = kept[owner[t.a]].source;
          errors.push_back(a == b ? "generalface: " + contour_name(a) + " intersects itself at " + fmt_point(at)
                                  : "generalface: " + contour_name(a) + " and " + contour_name(b) +
                                        " intersect at " + fmt_point(at));
          return false;
        }
      }
    }
  }
  // Contours that share a vertex must not cross there: the other contour's two edges
  // must both lie in one sector between this contour's two edges.
  if (face.shared_vertices) {
    std::map<std::pair<double, double>, std::vector<uint32_t>> at;
    for (uint32_t i = 0; i < P.size(); ++i) at[{P[i].x, P[i].y}].push_back(i);
    for (auto& [key, ids] : at) {
      if (ids.size() < 2) continue;
      auto nxt = [&](uint32_t i) { return segs[i].b; };
      auto prv = [&](uint32_t i) { return prevpt[i]; };
      const dvec2 c = P[ids[0]];
      for (size_t x = 0; x < ids.size(); ++x) {
        for (size_t y = x + 1; y < ids.size(); ++y) {
          const dvec2 a0 = P[prv(ids[x])], a1 = P[nxt(ids[x])];
          const dvec2 b0 = P[prv(ids[y])], b1 = P[nxt(ids[y])];
          // side of direction q relative to the cone a1 -> a0 (ccw from a1 to a0)
          auto in_cone = [&](dvec2 q) {
            const int s = orient2d(c, a1, a0, acc);
            const int o1 = orient2d(c, a1, q, acc), o2 = orient2d(c, q, a0, acc);
            return s >= 0 ? (o1 > 0 && o2 > 0) : (o1 > 0 || o2 > 0);
          };
          if (in_cone(b0) != in_cone(b1)) {
            errors.push_back("generalface: " + contour_name(kept[owner[ids[x]]].source) + " and " +
                             contour_name(kept[owner[ids[y]]].source) + " cross at " + fmt_point(c));
            return false;
          }
        }
      }
    }
  }

  // ---- nesting depth and orientation
  std::vector<dvec2> blo(kept.size(), dvec2(1e300)), bhi(kept.size(), dvec2(-1e300));
  for (size_t k = 0; k < kept.size(); ++k)
    for (const dvec2& p : kept[k].p) { blo[k] = glm::min(blo[k], p); bhi[k] = glm::max(bhi[k], p); }
  std::vector<int> depth(kept.size(), 0);
  for (size_t k = 0; k < kept.size(); ++k) {
    // A point strictly inside contour k near its first edge, off every other contour:
    // the midpoint of an edge cannot lie on another contour (no crossings, no touching
    // except at vertices).
    const dvec2 q = 0.5 * (kept[k].p[0] + kept[k].p[1]);
    for (size_t m = 0; m < kept.size(); ++m) {
      if (m == k || q.x < blo[m].x || q.x > bhi[m].x || q.y < blo[m].y || q.y > bhi[m].y) continue;
      if (inside_loop(kept[m].p, q, acc)) ++depth[k];
    }
  }
  if (depth[0] != 0) {
    errors.push_back("generalface: the outer contour lies inside another contour");
    return false;
  }
  for (size_t k = 0; k < kept.size(); ++k) {
    if (k > 0 && depth[k] == 0) {
      warnings.push_back("generalface: " + contour_name(kept[k].source) + " lies outside the outer contour; ignored");
      continue;
    }
    const bool want_ccw = depth[k] % 2 == 0;
    if ((signed_area(kept[k].p) > 0) != want_ccw) {
      std::reverse(kept[k].p.begin(), kept[k].p.end());
      std::reverse(kept[k].idx.begin(), kept[k].idx.end());
      ++face.reversed;
      warnings.push_back("generalface: " + contour_name(kept[k].source) + " was wound the wrong way (" +
                         (want_ccw ? "clockwise" : "counter-clockwise") + " at nesting depth " +
                         std::to_string(depth[k]) + "); reversed");
    }
    face.start.push_back(static_cast<uint32_t>(face.pts.size()));
    face.source_contour.push_back(kept[k].source);
    face.depth.push_back(depth[k]);
    for (size_t i = 0; i < kept[k].p.size(); ++i) {
      face.pts.push_back(kept[k].p[i]);
      const auto& src = kept[k].source == 0 ? in.outer : in.contours[kept[k].source - 1];
      face.pts3.push_back(src[kept[k].idx[i]]);
      face.source_index.push_back(kept[k].idx[i]);
    }
  }
  face.start.push_back(static_cast<uint32_t>(face.pts.size()));
  face.nxt.resize(face.pts.size());
  face.prv.resize(face.pts.size());
  for (size_t k = 0; k + 1 < face.start.size(); ++k) {
    const uint32_t b = face.start[k], e = face.start[k + 1];
    for (uint32_t i = b; i < e; ++i) {
      face.nxt[i] = i + 1 == e ? b : i + 1;
      face.prv[i] = i == b ? e - 1 : i - 1;
    }
  }
  return true;
}

}  // namespace slv::algo::gf
