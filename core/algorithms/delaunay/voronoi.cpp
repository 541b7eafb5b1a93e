#include "algorithms/delaunay/voronoi.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace slv::algo {
namespace {

// Liang-Barsky: clips p + t d, t in [t0, t1], to the box. False if nothing is left.
bool clip(glm::dvec2 p, glm::dvec2 d, double t0, double t1, glm::dvec2 lo, glm::dvec2 hi,
          glm::dvec2& a, glm::dvec2& b) {
  const double pp[4] = {-d.x, d.x, -d.y, d.y};
  const double qq[4] = {p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y};
  for (int i = 0; i < 4; ++i) {
    if (pp[i] == 0) {
      if (qq[i] < 0) return false;
      continue;
    }
    const double t = qq[i] / pp[i];
    if (pp[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (t0 > t1) return false;
  a = p + t0 * d;
  b = p + t1 * d;
  return true;
}

// Keeps the part of a convex polygon closer to s than to u (Sutherland-Hodgman).
std::vector<glm::dvec2> clip_bisector(const std::vector<glm::dvec2>& poly, glm::dvec2 s,
                                      glm::dvec2 u) {
  const glm::dvec2 n = u - s, m = (u + s) * 0.5;
  auto side = [&](glm::dvec2 x) { return glm::dot(x - m, n); };  // <= 0: s's side
  std::vector<glm::dvec2> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 p = poly[i], q = poly[(i + 1) % poly.size()];
    const double sp = side(p), sq = side(q);
    if (sp <= 0) out.push_back(p);
    if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

}  // namespace

VoronoiDiagram voronoi_from_delaunay(const qe::Mesh& dt, geom::Accuracy acc, double margin) {
  VoronoiDiagram v;
  const size_t nv = dt.vertex_count();
  v.cells.assign(nv, {});
  if (nv == 0) return v;
  auto site = [&](qe::Index i) { return glm::dvec2(dt.position[i].x, dt.position[i].y); };
  glm::dvec2 lo = site(0), hi = lo;
  for (qe::Index i = 1; i < nv; ++i) {
    lo = glm::min(lo, site(i));
    hi = glm::max(hi, site(i));
  }
  const double ext = std::max(hi.x - lo.x, hi.y - lo.y);
  const double grow = ext > 0 ? margin * ext : (margin > 0 ? margin : 1.0);
  v.box_min = lo - glm::dvec2(grow);
  v.box_max = hi + glm::dvec2(grow);
  // Vertices: one circumcentre per facet.
  std::vector<uint32_t> face_vertex(dt.face_count(), qe::kNone);
  for (qe::Index f = 0; f < dt.face_count(); ++f) {
    if (dt.is_hole(f) || dt.face_edge(f) == qe::kNone) continue;
    const qe::QEdge e = dt.face_edge(f);
    const uint32_t a = dt.org(e), b = dt.dest(e), c = dt.dest(dt.lnext(e));
    face_vertex[f] = uint32_t(v.vertices.size());
    v.vertices.push_back(geom::circumcenter(site(a), site(b), site(c), acc));
    v.vertex_sites.push_back({a, b, c});
  }
  // Edges: the dual of each Delaunay edge, a segment, a ray or a whole bisector line.
  for (qe::Index ed = 0; ed < dt.edge_capacity(); ++ed) {
    if (!dt.edge_alive(ed)) continue;
    const qe::QEdge e = qe::primal(ed);
    const uint32_t sa = dt.org(e), sb = dt.dest(e);
    const glm::dvec2 pa = site(sa), pb = site(sb);
    const glm::dvec2 out_dir{pb.y - pa.y, pa.x - pb.x};  // right of a -> b
    const uint32_t fl = face_vertex[dt.left(e)], fr = face_vertex[dt.right(e)];
    VoronoiEdge ve;
    ve.site_left = sa;
    ve.site_right = sb;
    bool keep = false;
    if (fl != qe::kNone && fr != qe::kNone) {
      const glm::dvec2 p = v.vertices[fl], q = v.vertices[fr];
      if (p != q) keep = clip(p, q - p, 0, 1, v.box_min, v.box_max, ve.a, ve.b);
    } else if (fl != qe::kNone) {
      keep = clip(v.vertices[fl], out_dir, 0, INFINITY, v.box_min, v.box_max, ve.a, ve.b);
    } else if (fr != qe::kNone) {
      keep = clip(v.vertices[fr], -out_dir, 0, INFINITY, v.box_min, v.box_max, ve.a, ve.b);
    } else {
      keep = clip((pa + pb) * 0.5, out_dir, -INFINITY, INFINITY, v.box_min, v.box_max, ve.a, ve.b);
    }
    if (keep && ve.a != ve.b) v.edges.push_back(ve);
  }
  // Cells: the box cut by the bisector of every Delaunay neighbour (the Delaunay
  // neighbours are exactly the sites whose bisectors bound the cell).
  const std::vector<glm::dvec2> box{v.box_min, {v.box_max.x, v.box_min.y}, v.box_max,
                                    {v.box_min.x, v.box_max.y}};
  const bool single = dt.edge_count() == 0;
  for (qe::Index i = 0; i < nv; ++i) {
    const qe::QEdge e0 = dt.vertex_edge(i);
    if (e0 == qe::kNone) {
      if (single && i == 0) v.cells[i] = box;
      continue;
    }
    std::vector<glm::dvec2> cell = box;
    qe::QEdge e = e0;
    do {
      cell = clip_bisector(cell, site(i), site(dt.dest(e)));
      e = dt.onext(e);
    } while (e != e0 && !cell.empty());
    v.cells[i] = std::move(cell);
  }
  return v;
}

}  // namespace slv::algo
