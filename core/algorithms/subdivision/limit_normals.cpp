// Limit normals from OpenSubdiv's limit tangent masks (see limit_normals.h).
//
// Ring order is OpenSubdiv's: the edges e_0 .. e_{n-1} leaving the vertex counter-
// clockwise (Onext), face i between e_i and e_{i+1} (the left face of e_i). At a
// boundary vertex the ring starts after the hole, so e_0 is the leading boundary edge,
// e_k the trailing one and faces 0 .. k-1 are the facets.
#include "algorithms/subdivision/limit_normals.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "quadedge/big_arrays.h"
#include "util/parallel.h"

namespace slv::algo::subdiv {
namespace {

constexpr size_t kParallelVertices = 50'000;  // below, one thread (parallel.h)
using glm::dvec3;
using qe::QEdge;

// The smooth tangent masks by valence (3 .. kMaxValence): OpenSubdiv's tan1 and tan2.
// Catmull-Clark: tan1 = sum 4 cos(i t) e_i + (cos(i t) + cos((i+1) t)) / (4 lambda - 1) f_i
// (f_i the vertex opposite in face i), tan2 = tan1 rotated by one index. Loop:
// tan1 = sum cos(i t) e_i, tan2 = sum sin(i t) e_i. (The regular cases OpenSubdiv
// writes out, valence 4 and 6, are these formulas at those valences.)
struct SmoothMasks {
  std::array<std::array<double, kMaxValence>, kMaxValence + 1> t1e{}, t1f{}, t2e{}, t2f{};
};

SmoothMasks make_masks(bool catmull_clark) {
  SmoothMasks M;
  for (int n = 3; n <= kMaxValence; ++n) {
    const double t = 2.0 * M_PI / n;
    if (catmull_clark) {
      const double lambda = 5.0 / 16.0 + (std::cos(t) + std::cos(0.5 * t) * std::sqrt(2.0 * (9.0 + std::cos(t)))) / 16.0;
      const double fs = 1.0 / (4.0 * lambda - 1.0);
      for (int i = 0; i < n; ++i) {
        M.t1e[n][i] = 4.0 * std::cos(i * t);
        M.t1f[n][i] = fs * (std::cos(i * t) + std::cos((i + 1) * t));
      }
      for (int i = 0; i < n; ++i) {
        M.t2e[n][i] = M.t1e[n][(i + n - 1) % n];
        M.t2f[n][i] = M.t1f[n][(i + n - 1) % n];
      }
    } else {
      for (int i = 0; i < n; ++i) {
        M.t1e[n][i] = std::cos(i * t);
        M.t2e[n][i] = std::sin(i * t);
      }
    }
  }
  return M;
}

const SmoothMasks& masks(bool catmull_clark) {
  static const SmoothMasks cc = make_masks(true), loop = make_masks(false);
  return catmull_clark ? cc : loop;
}

// The angle-weighted normal of the facet corners at v (Thuermer-Wuethrich), for the
// vertices whose limit normal is not one direction (see the header): one Onext walk.
dvec3 averaged_normal(const qe::Mesh& m, qe::Index v) {
  const QEdge first = m.vertex_edge(v);
  const dvec3& pv = m.position[v];
  dvec3 sum(0.0);
  QEdge e = first;
  do {
    const QEdge nx = m.onext(e);
    if (!m.is_hole(m.left(e))) {  // the facet between e and Onext(e)
      const dvec3 a = m.position[m.dest(e)] - pv, b = m.position[m.dest(nx)] - pv, c = glm::cross(a, b);
      const double lc = glm::length(c);
      if (lc > 0.0) sum += (std::atan2(lc, glm::dot(a, b)) / lc) * c;
    }
    e = nx;
  } while (e != first);
  const double l = glm::length(sum);
  return l > 0.0 ? sum / l : dvec3(0, 0, 1);
}

class Evaluator {
 public:
  Evaluator(const qe::Mesh& m, bool cc) : m_(m), cc_(cc), M_(masks(cc)) {}

  // A vertex prepare() found interior, smooth and with smooth edges: the smooth masks
  // over its tabled ring (n ring vertices, then for Catmull-Clark the n opposite ones).
  dvec3 plain_normal(qe::Index v, const uint32_t* row, int n, bool& limit) const {
    dvec3 t1, t2, nrm;
    smooth_tangents(m_.position[v], row, n, t1, t2);
    if (!unit_cross(t1, t2, nrm)) return normal(v, limit);
    limit = true;
    return nrm;
  }

  // The sides of an interior crease or corner vertex: one normal per sector.
  struct Sides {
    int count = 0;               // sectors given (0: none)
    QEdge start[kMaxValence];    // the sharp quarter-edge out of v that begins each sector
    dvec3 normal[kMaxValence];
  };

  // The unit normal of v; `limit` tells whether it came from the masks. At an interior
  // crease or corner vertex (which gets the averaged normal), `sides` receives each
  // sector's one-sided limit normal when asked for.
  dvec3 normal(qe::Index v, bool& limit, Sides* sides = nullptr) const {
    limit = false;
    const QEdge first = m_.vertex_edge(v);
    if (first == qe::kNone) return dvec3(0, 0, 1);
    QEdge ring[kMaxValence];
    int n = 0;
    QEdge e = first;
    do {
      if (n == kMaxValence) return averaged_normal(m_, v);
      ring[n++] = e;
      e = m_.onext(e);
    } while (e != first);
    const dvec3& pv = m_.position[v];
    // The hole in the ring, if any: the ring then starts at the edge after it.
    int hole = -1;
    for (int i = 0; i < n; ++i) {
      if (!m_.is_hole(m_.left(ring[i]))) continue;
      if (hole >= 0) return averaged_normal(m_, v);  // two holes: not one sheet
      hole = i;
    }
    if (hole >= 0) rotate_after(ring, n, hole);
    int sharp = 0;
    for (int i = 0; i < n; ++i) sharp += edge_sharp(ring, n, i);
    const bool vertex_sharp = (v < m_.vertex_sharpness.size() && m_.vertex_sharpness[v] > 0.0f) ||
                              (v < m_.vertex_corner.size() && m_.vertex_corner[v]);
    dvec3 t1(0.0), t2(0.0);
    bool ok;
    if (hole < 0) {
      // Smooth or Dart: the smooth masks. Crease, Corner: see the header.
      if (sides && sharp >= 2) sector_sides(ring, n, pv, vertex_sharp || sharp > 2, *sides);
      if (vertex_sharp || sharp >= 2) return averaged_normal(m_, v);
      ok = smooth(ring, n, pv, t1, t2);
    } else if (vertex_sharp || sharp > 2) {
      corner_tangents(ring[0], ring[1], pv, t1, t2);
      ok = true;
    } else {
      ok = boundary_crease(ring, n - 1, pv, t1, t2);
    }
    dvec3 nrm;
    if (!ok || !unit_cross(t1, t2, nrm)) return averaged_normal(m_, v);
    limit = true;
    return nrm;
  }

 private:
  const dvec3& P(qe::Index v) const { return m_.position[v]; }

  // An interior vertex with sharp edges a_0 < a_1 < ... in the ring: seen from one
  // sector (edges a_i .. a_{i+1}, the faces between), the sharp edges are a boundary,
  // and the refinement there is the refinement of the surface cut open along them (the
  // crease and corner rules are the boundary ones), so each sector's limit normal is
  // the boundary normal over the sector alone: the crease masks at a Crease vertex
  // (two sharp edges), the corner masks (the sector's first two edges, as OpenSubdiv
  // at a boundary corner) at a Corner (more, or a sharp vertex).
  void sector_sides(const QEdge* ring, int n, const dvec3& pv, bool corner, Sides& out) const {
    int at[kMaxValence], m = 0;
    for (int i = 0; i < n; ++i)
      if (edge_sharp(ring, n, i)) at[m++] = i;
    out.count = 0;
    QEdge sector[kMaxValence + 1];
    for (int s = 0; s < m; ++s) {
      const int a = at[s], k = (at[(s + 1) % m] - a + n - 1) % n + 1;  // the sector's facets
      dvec3 t1, t2;
      if (corner) {
        corner_tangents(ring[a], ring[(a + 1) % n], pv, t1, t2);
      } else {
        for (int i = 0; i <= k; ++i) sector[i] = ring[(a + i) % n];
        if (!boundary_crease(sector, k, pv, t1, t2)) return;
      }
      if (!unit_cross(t1, t2, out.normal[s])) return;
      out.start[s] = ring[a];
    }
    out.count = m;
  }

  // OpenSubdiv's corner masks: the tangents along the first two edges of the span.
  void corner_tangents(QEdge e0, QEdge e1, const dvec3& pv, dvec3& t1, dvec3& t2) const {
    t1 = P(m_.dest(e0)) - pv;
    t2 = P(m_.dest(e1)) - pv;
  }

  static void rotate_after(QEdge* ring, int n, int hole) {
    QEdge tmp[kMaxValence];
    for (int i = 0; i < n; ++i) tmp[i] = ring[(hole + 1 + i) % n];
    for (int i = 0; i < n; ++i) ring[i] = tmp[i];
  }

  bool edge_sharp(const QEdge* ring, int n, int i) const {
    const qe::Index ed = qe::edge_of(ring[i]);
    if (ed < m_.edge_sharpness.size() && m_.edge_sharpness[ed] > 0.0f) return true;
    // A boundary edge is an infinitely sharp crease (its right face is face i - 1).
    return m_.is_hole(m_.left(ring[i])) || m_.is_hole(m_.left(ring[(i + n - 1) % n]));
  }

  // The vertex opposite v in face i (a quad): false if the face is not a quad.
  bool opposite(const QEdge* ring, int n, int i, qe::Index& out) const {
    const QEdge l1 = m_.lnext(ring[i]);
    const QEdge l2 = m_.lnext(l1);
    if (m_.dest(l2) != m_.dest(ring[(i + 1) % n])) return false;
    out = m_.dest(l1);
    return true;
  }

  // The smooth masks over a ring row: edge neighbours row[0, n), for Catmull-Clark the
  // face-opposite vertices row[n, 2n). The weights sum to 0, so the points are taken
  // relative to v.
  void smooth_tangents(const dvec3& pv, const uint32_t* row, int n, dvec3& t1, dvec3& t2) const {
    t1 = t2 = dvec3(0.0);
    const auto &a = M_.t1e[n], &b = M_.t2e[n];
    for (int i = 0; i < n; ++i) {
      const dvec3 d = P(row[i]) - pv;
      t1 += a[i] * d;
      t2 += b[i] * d;
    }
    if (!cc_) return;
    const auto &fa = M_.t1f[n], &fb = M_.t2f[n];
    for (int i = 0; i < n; ++i) {
      const dvec3 d = P(row[n + i]) - pv;
      t1 += fa[i] * d;
      t2 += fb[i] * d;
    }
  }

  // The careful path's smooth case: the row gathered from the quad-edge ring.
  bool smooth(const QEdge* ring, int n, const dvec3& pv, dvec3& t1, dvec3& t2) const {
    if (n < 3) return false;  // Catmull-Clark valence 2 uses corner masks in no fixed order
    uint32_t row[2 * kMaxValence];
    for (int i = 0; i < n; ++i) row[i] = m_.dest(ring[i]);
    if (cc_)
      for (int i = 0; i < n; ++i)
        if (!opposite(ring, n, i, row[n + i])) return false;
    smooth_tangents(pv, row, n, t1, t2);
    return true;
  }

  static bool unit_cross(const dvec3& t1, const dvec3& t2, dvec3& out) {
    const dvec3 c = glm::cross(t1, t2);
    const double l = glm::length(c);
    if (!(l > 1e-300) || !std::isfinite(l)) return false;
    out = c / l;
    return true;
  }

  // A boundary crease vertex with k facets (edges 0 .. k, faces 0 .. k-1): tan1 along
  // the boundary (leading minus trailing edge), tan2 across the facets, inward, from
  // OpenSubdiv's assignCreaseLimitTangentMasks (Biermann et al. for Catmull-Clark).
  bool boundary_crease(const QEdge* ring, int k, const dvec3& pv, dvec3& t1, dvec3& t2) const {
    auto E = [&](int i) { return P(m_.dest(ring[i])) - pv; };  // relative to v: weights sum to 0
    t1 = E(0) - E(k);
    const int interior = k - 1;
    if (cc_) {
      auto F = [&](int i, dvec3& d) {
        qe::Index o;
        if (!opposite(ring, k + 1, i, o)) return false;
        d = P(o) - pv;
        return true;
      };
      dvec3 f;
      if (interior == 0) {
        t2 = 3.0 * (E(0) + E(1));
      } else if (interior == 1) {
        dvec3 f1;
        if (!F(0, f) || !F(1, f1)) return false;
        t2 = (-E(0) + 4.0 * E(1) - E(2) + f + f1) / 6.0;
      } else {
        const double kk = k, th = M_PI / kk, c = std::cos(th), s = std::sin(th);
        const double denom = 1.0 / (kk * (3.0 + c)), R = (c + 1.0) / s;
        t2 = (-R * (1.0 + 2.0 * c) * denom) * (E(0) + E(k));
        if (!F(0, f)) return false;
        t2 += (s * denom) * f;
        for (int i = 1; i < k; ++i) {
          const double si = std::sin(i * th), si1 = std::sin((i + 1) * th);
          if (!F(i, f)) return false;
          t2 += (4.0 * si * denom) * E(i) + ((si + si1) * denom) * f;
        }
      }
      return true;
    }
    if (interior == 0) {
      t2 = E(0) + E(1);
    } else if (interior == 1) {
      t2 = E(1);
    } else if (interior == 2) {
      t2 = -0.5 * (E(0) + E(3)) + E(1) + E(2);
    } else {
      const double th = M_PI / k;
      t2 = (-3.0 * std::sin(th)) * (E(0) + E(k));
      const double ec = -6.0 * (std::cos(th) - 1.0);
      for (int i = 1; i <= interior; ++i) t2 += (ec * std::sin(i * th)) * E(i);
    }
    return true;
  }

  const qe::Mesh& m_;
  bool cc_;
  const SmoothMasks& M_;
};

}  // namespace

void LimitNormals::prepare(const qe::Mesh& m, bool catmull_clark) {
  catmull_clark_ = catmull_clark;
  const size_t nv = m.vertex_count();
  std::vector<uint8_t> careful(nv, 0);
  for (size_t v = 0; v < nv; ++v)
    careful[v] = (v < m.vertex_sharpness.size() && m.vertex_sharpness[v] > 0.0f) ||
                 (v < m.vertex_corner.size() && m.vertex_corner[v]);
  // One pass over the edges: the ends of boundary and sharp edges.
  const size_t ne = m.edge_capacity();
  for (qe::Index ed = 0; ed < ne; ++ed) {
    if (!m.edge_alive(ed)) continue;
    const QEdge e = qe::primal(ed);
    const qe::Index l = m.left(e), r = m.right(e);
    const bool hole = (l != qe::kNone && m.is_hole(l)) || (r != qe::kNone && m.is_hole(r));
    const bool sharp = ed < m.edge_sharpness.size() && m.edge_sharpness[ed] > 0.0f;
    if (!hole && !sharp) continue;
    careful[m.org(e)] = careful[m.dest(e)] = 1;
  }
  // The rings of the others (a ring that is too small or too large: careful too),
  // each half of the vertices into its own table (by two threads on large meshes).
  qe::big_resize(ring_begin_, nv + 1);
  split_ = util::use_two_threads(nv, kParallelVertices) ? nv / 2 : nv;
  util::parallel_halves(nv, kParallelVertices, [&](size_t lo, size_t hi) {
    write_rings(m, careful, lo, hi, ring_[lo == 0 ? 0 : 1]);
  });
  if (split_ == nv) ring_[1].clear();
}

// Rows [lo, hi) of the ring table. (Walking eight rings in lockstep, so that their
// independent load chains overlap, measured no faster: the out-of-order core already
// keeps about as many misses in flight as it can.)
void LimitNormals::write_rings(const qe::Mesh& m, const std::vector<uint8_t>& careful, size_t lo, size_t hi,
                               std::vector<uint32_t>& table) {
  table.clear();
  qe::reserve_big(table, (catmull_clark_ ? 8 : 6) * (hi - lo) + 64);
  if (lo == 0) ring_begin_[0] = 0;  // (ring_begin_[split_] is the first half's end)
  QEdge ring[kMaxValence];
  for (size_t v = lo; v < hi; ++v) {
    const QEdge first = careful[v] ? qe::kNone : m.vertex_edge(qe::Index(v));
    int n = 0;
    if (first != qe::kNone) {
      QEdge e = first;
      do {
        if (n == kMaxValence) { n = 0; break; }  // too large: careful path
        ring[n++] = e;
        e = m.onext(e);
      } while (e != first);
    }
    if (n >= 3) {
      for (int i = 0; i < n; ++i) table.push_back(m.dest(ring[i]));
      if (catmull_clark_)  // the vertex opposite v in face i (every face a quad)
        for (int i = 0; i < n; ++i) table.push_back(m.dest(m.lnext(ring[i])));
    }
    ring_begin_[v + 1] = uint32_t(table.size());
  }
}

LimitNormalCounts LimitNormals::evaluate(const qe::Mesh& m, std::vector<glm::dvec3>& out,
                                         std::vector<std::pair<qe::QEdge, glm::dvec3>>* sectors) const {
  const size_t nv = m.vertex_count();
  qe::big_resize(out, nv);  // every entry is written below
  const Evaluator ev(m, catmull_clark_);
  const bool prepared = ring_begin_.size() == nv + 1;  // else every vertex takes the careful path
  const int per = catmull_clark_ ? 2 : 1;              // table entries per ring edge
  size_t limit[2] = {0, 0};
  std::vector<std::pair<QEdge, dvec3>> sides[2];  // each half's, in vertex order
  size_t sectored[2] = {0, 0};  // vertices given sector normals, per half
  util::parallel_halves(nv, kParallelVertices, [&](size_t lo, size_t hi) {
    size_t count = 0, sector_vertices = 0;
    auto& mine = sides[lo == 0 ? 0 : 1];
    mine.clear();
    for (size_t v = lo; v < hi; ++v) {
      bool lim = false;
      // Row v is in the second table from split_ on, its offsets starting at 0 there.
      const uint32_t* table = v < split_ ? ring_[0].data() : ring_[1].data();
      const uint32_t b = prepared ? (v == split_ ? 0 : ring_begin_[v]) : 0;
      const uint32_t len = prepared ? ring_begin_[v + 1] - b : 0;
      if (len) {
        out[v] = ev.plain_normal(qe::Index(v), table + b, int(len) / per, lim);
      } else {
        Evaluator::Sides s;
        out[v] = ev.normal(qe::Index(v), lim, sectors ? &s : nullptr);
        for (int i = 0; i < s.count; ++i) mine.emplace_back(s.start[i], s.normal[i]);
        sector_vertices += s.count > 0;
      }
      count += lim;
    }
    limit[lo == 0 ? 0 : 1] = count;
    sectored[lo == 0 ? 0 : 1] = sector_vertices;
  });
  LimitNormalCounts c;
  c.limit = limit[0] + limit[1];
  c.averaged = nv - c.limit;
  if (sectors) {
    sectors->assign(sides[0].begin(), sides[0].end());
    sectors->insert(sectors->end(), sides[1].begin(), sides[1].end());
    qe::sort_sector_normals(*sectors);
    c.sector_vertices = sectored[0] + sectored[1];
  }
  return c;
}

LimitNormalCounts limit_normals(const qe::Mesh& m, bool catmull_clark, std::vector<glm::dvec3>& out) {
  LimitNormals ln;
  ln.prepare(m, catmull_clark);
  return ln.evaluate(m, out);
}

}  // namespace slv::algo::subdiv
