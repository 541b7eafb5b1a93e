// The generalized Voronoi diagram of the contours by Boost.Polygon's sweep (exact
// predicates on integer input), mapped into our own half-edge arrays, filtered to the
// inside of the face, with parabolic arcs sampled to a chord tolerance.
//
// Quantisation: Boost.Polygon takes integer coordinates. Plane coordinates are snapped
// to a grid of step q = 2^k chosen so the face spans 2^30 to 2^31 steps (q is at most 1e-9
// of the extent); the sites of the diagram are the snapped contours, exactly.
#include <algorithm>
#include <chrono>
#include <cmath>

#include <boost/polygon/point_data.hpp>
#include <boost/polygon/segment_data.hpp>
#include <boost/polygon/voronoi.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "algorithms/generalface/generalface.h"
#include "algorithms/generalface/planar_face.h"

namespace slv::algo {

using glm::dvec2;
namespace bp = boost::polygon;

double site_distance(const VoronoiSite& s, dvec2 p) {
  if (!s.is_segment) return glm::length(p - s.a);
  const dvec2 d = s.b - s.a;
  const double L2 = glm::dot(d, d);
  const double t = L2 > 0 ? std::clamp(glm::dot(p - s.a, d) / L2, 0.0, 1.0) : 0.0;
  return glm::length(p - (s.a + t * d));
}

namespace {

// The parabola of points equidistant from point p and the line of segment (a, b), as
// a function of the foot parameter t along the segment direction.
struct Parabola {
  dvec2 a, dir, nrm;  // frame: origin a, unit direction, unit left normal
  double tp, hp;      // p in that frame
  Parabola(dvec2 p, dvec2 sa, dvec2 sb) : a(sa) {
    dir = glm::normalize(sb - sa);
    nrm = dvec2(-dir.y, dir.x);
    tp = glm::dot(p - a, dir);
    hp = glm::dot(p - a, nrm);
  }
  double t_of(dvec2 x) const { return glm::dot(x - a, dir); }
  dvec2 at(double t) const { return a + t * dir + ((t - tp) * (t - tp) + hp * hp) / (2 * hp) * nrm; }
};

void sample_parabola(const Parabola& pb, double t0, double t1, dvec2 x0, dvec2 x1, double tol,
                     int depth, std::vector<dvec2>& out) {
  const double tm = 0.5 * (t0 + t1);
  const dvec2 xm = pb.at(tm);
  const dvec2 ch = x1 - x0;
  const double L = glm::length(ch);
  const double dev = L > 0 ? std::abs(ch.x * (xm.y - x0.y) - ch.y * (xm.x - x0.x)) / L : glm::length(xm - x0);
  if (depth < 24 && dev > tol) {
    sample_parabola(pb, t0, tm, x0, xm, tol, depth + 1, out);
    sample_parabola(pb, tm, t1, xm, x1, tol, depth + 1, out);
  } else {
    out.push_back(x1);
  }
}

}  // namespace

SegmentVoronoi segment_voronoi(const GeneralFaceInput& in, double tol) {
  const auto t0 = std::chrono::steady_clock::now();
  SegmentVoronoi vd;
  vd.tolerance = tol;
  gf::PlanarFace face;
  gf::PrepareOptions opt;
  opt.allow_shared_vertices = false;  // Boost needs segments that meet only at their ends
  if (!gf::prepare_face(in, opt, face, vd.warnings, vd.errors)) return vd;
  vd.origin = face.origin;
  vd.axis_u = face.u;
  vd.axis_v = face.v;
  const geom::Accuracy acc = in.accuracy;

  // ---- quantise
  dvec2 lo(1e300), hi(-1e300);
  for (const dvec2& p : face.pts) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  const dvec2 c = 0.5 * (lo + hi);
  const double ext = std::max({hi.x - lo.x, hi.y - lo.y, 1e-300});
  const double q = std::ldexp(1.0, std::ilogb(ext) - 30);  // ext / q in [2^30, 2^31)
  vd.quantum = q;
  if (!(tol > 0)) tol = vd.tolerance = 1e-3 * ext;
  struct QV { long x, y; uint32_t src; };
  std::vector<dvec2> P;                 // snapped vertices (plane coordinates)
  std::vector<uint32_t> cstart{0};
  std::vector<int> ccontour;
  size_t merged = 0;
  for (size_t k = 0; k < face.contour_count(); ++k) {
    std::vector<dvec2> loop;
    for (uint32_t i = face.start[k]; i < face.start[k + 1]; ++i) {
      const dvec2 s = c + q * dvec2(std::nearbyint((face.pts[i].x - c.x) / q), std::nearbyint((face.pts[i].y - c.y) / q));
      if (!loop.empty() && loop.back() == s) { ++merged; continue; }
      loop.push_back(s);
    }
    while (loop.size() > 1 && loop.back() == loop.front()) { loop.pop_back(); ++merged; }
    if (loop.size() < 3) { vd.warnings.push_back("generalface voronoi: a contour vanished when snapped to the grid"); continue; }
    P.insert(P.end(), loop.begin(), loop.end());
    cstart.push_back(static_cast<uint32_t>(P.size()));
    ccontour.push_back(face.source_contour[k]);
  }
  if (merged)
    vd.warnings.push_back("generalface voronoi: " + std::to_string(merged) +
                          " point(s) closer than the grid step merged");
  const uint32_t V = static_cast<uint32_t>(P.size());
  std::vector<uint32_t> nxt(V), prv(V);
  vd.sites.resize(2 * size_t(V));
  for (size_t k = 0; k + 1 < cstart.size(); ++k) {
    for (uint32_t i = cstart[k]; i < cstart[k + 1]; ++i) {
      nxt[i] = i + 1 == cstart[k + 1] ? cstart[k] : i + 1;
      prv[i] = i == cstart[k] ? cstart[k + 1] - 1 : i - 1;
      VoronoiSite& pt = vd.sites[i];
      pt.a = P[i];
      pt.contour = ccontour[k];
      pt.index = static_cast<int>(i - cstart[k]);
      VoronoiSite& sg = vd.sites[V + i];
      sg.is_segment = true;
      sg.a = P[i];
      sg.contour = ccontour[k];
      sg.index = static_cast<int>(i - cstart[k]);
    }
  }
  for (uint32_t i = 0; i < V; ++i) {
    vd.sites[V + i].b = P[nxt[i]];
    vd.sites[i].reflex = geom::orient2d(P[prv[i]], P[i], P[nxt[i]], acc) < 0;
  }
  auto to_int = [&](dvec2 p) {
    return bp::point_data<int>(static_cast<int>(std::lround((p.x - c.x) / q)), static_cast<int>(std::lround((p.y - c.y) / q)));
  };
  std::vector<bp::segment_data<int>> segs;
  segs.reserve(V);
  for (uint32_t i = 0; i < V; ++i) segs.emplace_back(to_int(P[i]), to_int(P[nxt[i]]));
  bp::voronoi_diagram<double> bvd;
  bp::construct_voronoi(segs.begin(), segs.end(), &bvd);

  auto from_b = [&](const bp::voronoi_vertex<double>* v) { return c + q * dvec2(v->x(), v->y()); };
  auto cell_site = [&](const bp::voronoi_cell<double>& cell) -> uint32_t {
    const uint32_t k = static_cast<uint32_t>(cell.source_index());
    switch (cell.source_category()) {
      case bp::SOURCE_CATEGORY_SEGMENT_START_POINT: return k;
      case bp::SOURCE_CATEGORY_SEGMENT_END_POINT: return nxt[k];
      default: return V + k;
    }
  };
  // Is x (a point of an edge of site s's cell) inside the face? Its nearest contour
  // point is on s, and the straight way there crosses no contour: so x is inside iff it
  // is on the interior side of s (left of a segment; in the interior wedge of a vertex).
  auto inside_of = [&](uint32_t s, dvec2 x) -> int {
    if (s >= V) return geom::orient2d(P[s - V], P[nxt[s - V]], x, acc);
    const int o1 = geom::orient2d(P[prv[s]], P[s], x, acc), o2 = geom::orient2d(P[s], P[nxt[s]], x, acc);
    if (vd.sites[s].reflex) return (o1 > 0 || o2 > 0) ? 1 : -1;
    return (o1 > 0 && o2 > 0) ? 1 : -1;
  };

  // ---- edges inside the face
  std::vector<int> vmap(bvd.vertices().size(), -1);
  auto vid = [&](const bp::voronoi_vertex<double>* v, uint32_t site) {
    const size_t i = static_cast<size_t>(v - &bvd.vertices()[0]);
    if (vmap[i] < 0) {
      vmap[i] = static_cast<int>(vd.vertex_pos.size());
      const dvec2 x = from_b(v);
      vd.vertex_pos.push_back(x);
      vd.vertex_radius.push_back(site_distance(vd.sites[site], x));
    }
    return static_cast<uint32_t>(vmap[i]);
  };
  vd.cell_half_edges.resize(vd.sites.size());
  const auto& E = bvd.edges();
  for (size_t i = 0; i < E.size(); i += 2) {
    const auto& e = E[i];
    const auto& tw = E[i + 1];
    if (!e.vertex0() || !e.vertex1()) continue;  // infinite: outside a bounded face
    const uint32_t s0 = cell_site(*e.cell()), s1 = cell_site(*tw.cell());
    const dvec2 x0 = from_b(e.vertex0()), x1 = from_b(e.vertex1());
    std::vector<dvec2> poly{x0};
    if (e.is_curved()) {
      const uint32_t ps = s0 < V ? s0 : s1, ss = s0 < V ? s1 : s0;
      const Parabola pb(P[ps], vd.sites[ss].a, vd.sites[ss].b);
      sample_parabola(pb, pb.t_of(x0), pb.t_of(x1), x0, x1, tol, 0, poly);
    } else {
      poly.push_back(x1);
    }
    const dvec2 mid = poly.size() > 2 ? poly[poly.size() / 2] : 0.5 * (x0 + x1);
    // Test with a segment site when there is one (cheaper and never ambiguous).
    const uint32_t st = s0 >= V ? s0 : s1;
    if (inside_of(st, mid) <= 0) continue;
    const uint32_t k = static_cast<uint32_t>(vd.edge_curved.size());
    vd.edge_curved.push_back(e.is_curved() ? 1 : 0);
    vd.edge_secondary.push_back(e.is_secondary() ? 1 : 0);
    vd.edge_polyline.push_back(std::move(poly));
    vd.he_site.push_back(s0);
    vd.he_site.push_back(s1);
    vd.he_from.push_back(vid(e.vertex0(), s0));
    vd.he_from.push_back(vid(e.vertex1(), s1));
    vd.cell_half_edges[s0].push_back(2 * k);
    vd.cell_half_edges[s1].push_back(2 * k + 1);
  }
  vd.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return vd;
}

}  // namespace slv::algo
