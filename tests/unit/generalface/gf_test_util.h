// Shared helpers for the generalface tests: input shapes and independent checks.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "geom/predicates.h"
#include "algorithms/generalface/generalface.h"
#include "quadedge/checks.h"
#include "quadedge/mesh.h"

namespace gft {

using glm::dvec2;
using glm::dvec3;
using slv::algo::GeneralFaceInput;

inline std::vector<dvec3> loop(std::initializer_list<std::array<double, 2>> pts) {
  std::vector<dvec3> r;
  for (auto& p : pts) r.emplace_back(p[0], p[1], 0.0);
  return r;
}

// The seed's annulus: concave pentagon with one quadrilateral hole.
inline GeneralFaceInput annulus() {
  GeneralFaceInput in;
  in.outer = loop({{2, 3}, {0, 2}, {-2, 3}, {-2, -2}, {2, -2}});
  in.contours.push_back(loop({{1, -1}, {-0.9, -0.9}, {-1, 1}, {1.1, 1.1}}));
  return in;
}

// A circle of n points, radius r around c, counter-clockwise (or clockwise), with a
// small random jitter of the radius so the input is in general position.
inline std::vector<dvec3> circle(dvec2 c, double r, int n, bool ccw, std::mt19937* rng = nullptr,
                                 double jitter = 0.0) {
  std::vector<dvec3> p;
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < n; ++i) {
    const double th = 2 * M_PI * i / n * (ccw ? 1 : -1) + 0.1234;
    const double rr = r * (1 + (rng ? jitter * u(*rng) : 0.0));
    p.emplace_back(c.x + rr * std::cos(th), c.y + rr * std::sin(th), 0.0);
  }
  return p;
}

// A star-shaped random polygon with holes on a grid inside it.
inline GeneralFaceInput random_face(unsigned seed, int n_outer, int holes_per_side, int n_hole) {
  std::mt19937 rng(seed);
  GeneralFaceInput in;
  in.outer = circle({0, 0}, 10.0, n_outer, true, &rng, 0.08);
  const double span = 10.0 * 0.6;
  for (int i = 0; i < holes_per_side; ++i)
    for (int j = 0; j < holes_per_side; ++j) {
      const double x = -span / 2 + span * (i + 0.5) / holes_per_side;
      const double y = -span / 2 + span * (j + 0.5) / holes_per_side;
      in.contours.push_back(circle({x, y}, 0.3 * span / holes_per_side, n_hole, false, &rng, 0.2));
    }
  return in;
}

inline double loop_area(const std::vector<dvec3>& p) {
  double a = 0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += p[j].x * p[i].y - p[i].x * p[j].y;
  return 0.5 * a;
}

// Facets of a mesh as vertex triples (counter-clockwise as stored).
inline std::vector<std::array<uint32_t, 3>> triangles_of(const slv::qe::Mesh& m) {
  std::vector<std::array<uint32_t, 3>> t;
  for (slv::qe::Index f = 0; f < m.face_count(); ++f) {
    if (m.is_hole(f)) continue;
    const slv::qe::QEdge e = m.face_edge(f);
    t.push_back({m.org(e), m.org(m.lnext(e)), m.org(m.lnext(m.lnext(e)))});
  }
  return t;
}

// Triangles as sorted coordinate triples, comparable across implementations.
using TriKey = std::array<std::pair<double, double>, 3>;
inline std::set<TriKey> triangle_keys(const slv::qe::Mesh& m) {
  std::set<TriKey> s;
  for (auto& t : triangles_of(m)) {
    TriKey k;
    for (int i = 0; i < 3; ++i) k[i] = {m.position[t[i]].x, m.position[t[i]].y};
    std::sort(k.begin(), k.end());
    s.insert(k);
  }
  return s;
}

struct CdtCheck {
  std::vector<std::string> problems;
  size_t triangles = 0;
  double area = 0;
};

// Independent checks of a 2D CDT (z = 0 input): mesh consistency, every facet a
// positive triangle, every contour edge an edge, every other interior edge locally
// Delaunay (exact incircle), the area.
inline CdtCheck check_cdt(const GeneralFaceInput& in, const slv::qe::Mesh& m) {
  CdtCheck r;
  for (auto& s : slv::qe::check_mesh(m)) r.problems.push_back("mesh: " + s);
  std::map<std::pair<double, double>, uint32_t> id;
  for (uint32_t v = 0; v < m.vertex_count(); ++v) id[{m.position[v].x, m.position[v].y}] = v;
  auto P = [&](uint32_t v) { return dvec2(m.position[v].x, m.position[v].y); };
  std::set<std::pair<uint32_t, uint32_t>> con;
  for (size_t c = 0; c <= in.contours.size(); ++c) {
    const auto& l = c == 0 ? in.outer : in.contours[c - 1];
    for (size_t i = 0; i < l.size(); ++i) {
      const auto a = id.find({l[i].x, l[i].y}), b = id.find({l[(i + 1) % l.size()].x, l[(i + 1) % l.size()].y});
      if (a == id.end() || b == id.end()) { r.problems.push_back("contour point missing from the mesh"); continue; }
      if (a->second == b->second) continue;
      con.insert({std::min(a->second, b->second), std::max(a->second, b->second)});
    }
  }
  for (auto [a, b] : con) {
    bool found = false;
    for (slv::qe::Index e = 0; e < m.edge_capacity() && !found; ++e) {
      if (!m.edge_alive(e)) continue;
      const auto q = slv::qe::primal(e);
      found = (m.org(q) == a && m.dest(q) == b) || (m.org(q) == b && m.dest(q) == a);
    }
    if (!found) r.problems.push_back("contour edge missing");
  }
  for (auto& t : triangles_of(m)) {
    ++r.triangles;
    const int o = slv::geom::orient2d(P(t[0]), P(t[1]), P(t[2]));
    if (o <= 0) r.problems.push_back("facet not counter-clockwise");
    const dvec2 a = P(t[0]), b = P(t[1]), c = P(t[2]);
    r.area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  for (slv::qe::Index e = 0; e < m.edge_capacity(); ++e) {
    if (!m.edge_alive(e) || m.is_boundary_edge(e)) continue;
    const auto q = slv::qe::primal(e);
    const uint32_t a = m.org(q), b = m.dest(q);
    if (con.count({std::min(a, b), std::max(a, b)})) continue;
    // left triangle (a, b, c), right triangle (b, a, d)
    const uint32_t c = m.dest(m.lnext(q));
    const uint32_t d = m.dest(m.lnext(slv::qe::sym(q)));
    if (slv::geom::incircle(P(a), P(b), P(c), P(d)) > 0) r.problems.push_back("edge not locally Delaunay");
  }
  return r;
}

// Area inside the outer contour and outside the holes (holes at nesting depth 1).
inline double face_area(const GeneralFaceInput& in) {
  double a = std::abs(loop_area(in.outer));
  for (auto& h : in.contours) a -= std::abs(loop_area(h));
  return a;
}

inline size_t total_points(const GeneralFaceInput& in) {
  size_t n = in.outer.size();
  for (auto& h : in.contours) n += h.size();
  return n;
}

// Distance from p to the nearest contour segment of the input.
inline double contour_distance(const GeneralFaceInput& in, dvec2 p) {
  double best = 1e300;
  for (size_t c = 0; c <= in.contours.size(); ++c) {
    const auto& l = c == 0 ? in.outer : in.contours[c - 1];
    for (size_t i = 0; i < l.size(); ++i) {
      slv::algo::VoronoiSite s;
      s.is_segment = true;
      s.a = dvec2(l[i]);
      s.b = dvec2(l[(i + 1) % l.size()]);
      best = std::min(best, slv::algo::site_distance(s, p));
    }
  }
  return best;
}

inline bool inside_loop(const std::vector<dvec3>& poly, dvec2 p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const dvec2 a(poly[j]), b(poly[i]);
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}
inline bool inside_face(const GeneralFaceInput& in, dvec2 p) {
  if (!inside_loop(in.outer, p)) return false;
  for (auto& h : in.contours) if (inside_loop(h, p)) return false;
  return true;
}

}  // namespace gft
