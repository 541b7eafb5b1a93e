#include "scene/print_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <glm/geometric.hpp>

#include "algorithms/offset/self_intersections.h"
#include "quadedge/builder.h"
#include "scene/node.h"
#include "scene/scene.h"
#include "scene/stats.h"

namespace slv::scene {

namespace {

struct Triangle {
  glm::dvec3 a, b, c;
  uint32_t facet;
};

// Möller-Trumbore: the distance along `dir` (unit) from `o` to the triangle, or -1.
double ray_hit(const glm::dvec3& o, const glm::dvec3& dir, const Triangle& t) {
  const glm::dvec3 e1 = t.b - t.a, e2 = t.c - t.a, p = glm::cross(dir, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return -1;
  const double inv = 1.0 / det;
  const glm::dvec3 s = o - t.a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0 || u > 1) return -1;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(dir, q) * inv;
  if (v < 0 || u + v > 1) return -1;
  return glm::dot(e2, q) * inv;
}

}  // namespace

PrintReport print_check(const qe::Mesh& m, size_t ray_budget) {
  PrintReport r;
  std::vector<Triangle> tris;
  std::vector<std::pair<glm::dvec3, glm::dvec3>> centres;  // per facet: centroid, unit normal
  for (qe::Index f = 0; f < m.face_count(); ++f) {
    if (m.is_hole(f) || m.face_edge(f) == qe::kNone) continue;
    const qe::QEdge start = m.face_edge(f);
    std::vector<glm::dvec3> loop;
    qe::QEdge e = start;
    do {
      loop.push_back(m.position[m.org(e)]);
      e = m.lnext(e);
    } while (e != start && loop.size() <= m.edge_capacity());
    glm::dvec3 area(0.0), centroid(0.0);
    for (size_t i = 1; i + 1 < loop.size(); ++i) {
      tris.push_back({loop[0], loop[i], loop[i + 1], uint32_t(r.facets)});
      area += glm::cross(loop[i] - loop[0], loop[i + 1] - loop[0]);
      // Signed volume: the tetrahedra from the origin to each triangle.
      r.volume += glm::dot(loop[0], glm::cross(loop[i], loop[i + 1])) / 6.0;
    }
    for (const glm::dvec3& p : loop) centroid += p;
    centroid /= double(std::max<size_t>(1, loop.size()));
    const double len = glm::length(area);
    centres.emplace_back(centroid, len > 0 ? area / len : glm::dvec3(0.0));
    ++r.facets;
  }
  for (qe::Index ed = 0; ed < m.edge_capacity(); ++ed)
    if (m.edge_alive(ed) && m.is_boundary_edge(ed)) ++r.boundary_edges;
  // A vertex is manifold when the faces around it form one fan: at most one hole
  // among them, and none where the mesh is closed.
  for (qe::Index v = 0; v < m.vertex_count(); ++v) {
    const qe::QEdge first = m.vertex_edge(v);
    if (first == qe::kNone) continue;
    size_t holes = 0, guard = 0;
    qe::QEdge e = first;
    do {
      if (m.is_hole(m.left(e))) ++holes;
      e = m.onext(e);
    } while (e != first && ++guard <= m.edge_capacity());
    if (holes > 1) ++r.nonmanifold_vertices;
  }
  r.self_intersections = algo::count_intersecting_facet_pairs(m);
  r.facets_total = r.facets;
  // The wall: from facet centres inward; the nearest other facet hit is the wall's
  // thickness there. Facets sampled evenly when all of them would cost too much.
  if (r.boundary_edges == 0 && !tris.empty()) {
    const size_t samples = std::clamp<size_t>(ray_budget / std::max<size_t>(1, tris.size()), 1, centres.size());
    const double step = double(centres.size()) / double(samples);
    const double inward = r.volume >= 0 ? -1.0 : 1.0;
    double best = HUGE_VAL;
    for (size_t k = 0; k < samples; ++k) {
      const size_t f = std::min(centres.size() - 1, size_t(double(k) * step));
      const glm::dvec3 n = centres[f].second * inward;
      if (glm::length(n) == 0) continue;
      double nearest = HUGE_VAL;
      for (const Triangle& t : tris) {
        if (t.facet == f) continue;
        const double d = ray_hit(centres[f].first, n, t);
        if (d > 1e-12 && d < nearest) nearest = d;
      }
      if (nearest < best) best = nearest;
      ++r.wall_samples;
    }
    if (std::isfinite(best)) r.thinnest_wall = best;
  }
  r.printable = r.facets > 0 && r.boundary_edges == 0 && r.nonmanifold_vertices == 0 && r.self_intersections == 0 &&
                r.volume > 0;
  return r;
}

std::string PrintReport::line() const {
  std::string problems;
  auto add = [&](const std::string& p) { problems += (problems.empty() ? "" : ", ") + p; };
  if (facets == 0) add("no facets");
  if (boundary_edges) add(std::to_string(boundary_edges) + " boundary edges (not closed)");
  if (nonmanifold_vertices) add(std::to_string(nonmanifold_vertices) + " non-manifold vertices");
  if (self_intersections) add(std::to_string(self_intersections) + " self-intersecting facet pairs");
  if (facets && !boundary_edges && volume <= 0) add("inside out (negative volume)");
  char nums[160];
  if (thinnest_wall >= 0)
    std::snprintf(nums, sizeof nums, "%zu facets, volume %.4g, thinnest wall %.3g (%zu of %zu facets sampled)", facets,
                  volume, thinnest_wall, wall_samples, facets_total);
  else
    std::snprintf(nums, sizeof nums, "%zu facets, volume %.4g", facets, volume);
  return node + ": " + (printable ? "printable" : "NOT printable: " + problems) + "; " + nums;
}

std::vector<PrintReport> print_check_frame(const Scene& scene, const Frame& frame) {
  std::vector<PrintReport> out;
  std::set<std::string> seen;
  for (const WindowFrame& w : frame.windows)
    for (const View& v : w.views)
      for (const DrawItem& it : v.items) {
        if (!it.mesh || it.unlit || !seen.insert(it.node_id).second) continue;
        const GeometryNode* g = scene.find_geometry(it.node_id);
        if (!g || g->unfinished()) continue;
        // Nodes without a kernel mesh of their own (objects of faces, primitives):
        // the mesh their facets make, as an STL export would write them.
        qe::Mesh built;
        const qe::Mesh* m = g->mesh();
        if (!m) {
          qe::PolygonSoup soup;
          if (!node_soup(*g, soup)) continue;
          qe::build_mesh(soup, built);
          m = &built;
        }
        PrintReport r = print_check(*m);
        r.node = g->keyword() + " " + g->id();
        out.push_back(std::move(r));
      }
  return out;
}

}  // namespace slv::scene
