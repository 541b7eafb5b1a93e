// Voronoi extraction, CONES/PLANES geometry and moving-point repair. Brute force is
// the oracle: every Voronoi vertex is equidistant from its three sites and no site is
// closer; the clipped cells tile the box; the highest plane is the nearest site's; a
// repaired triangulation has exactly the edges of a fresh one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <glm/geometric.hpp>

#include "algorithms/delaunay/delaunay.h"
#include "algorithms/delaunay/site_surfaces.h"
#include "algorithms/delaunay/voronoi.h"
#include "quadedge/checks.h"

using slv::geom::Accuracy;
using slv::algo::DelaunayType;

namespace {

std::vector<glm::dvec2> rnd(size_t n, uint32_t seed, double scale = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<glm::dvec2> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  return p;
}

double poly_area(const std::vector<glm::dvec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto &u = p[i], &v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return a / 2;
}

std::set<std::pair<uint32_t, uint32_t>> edge_ids(const slv::qe::Mesh& m) {
  std::set<std::pair<uint32_t, uint32_t>> s;
  for (slv::qe::Index ed = 0; ed < m.edge_capacity(); ++ed) {
    if (!m.edge_alive(ed)) continue;
    uint32_t a = m.org(slv::qe::primal(ed)), b = m.dest(slv::qe::primal(ed));
    s.insert({std::min(a, b), std::max(a, b)});
  }
  return s;
}

void check_voronoi(const std::vector<glm::dvec2>& pts, Accuracy acc) {
  slv::qe::Mesh m;
  slv::algo::delaunay(pts, DelaunayType::DivideAndConquer, Accuracy::Float, false, m);
  const auto v = slv::algo::voronoi_from_delaunay(m, acc, 0.2);
  ASSERT_EQ(v.vertices.size(), m.facet_count());
  const double scale = glm::length(v.box_max - v.box_min);
  size_t closer = 0;
  for (size_t i = 0; i < v.vertices.size(); ++i) {
    const glm::dvec2 c = v.vertices[i];
    const double r0 = glm::distance(c, pts[v.vertex_sites[i][0]]);
    for (uint32_t s : v.vertex_sites[i])
      EXPECT_NEAR(glm::distance(c, pts[s]), r0, 1e-9 * std::max(r0, scale));
    for (const auto& p : pts) closer += glm::distance(c, p) < r0 - 1e-9 * std::max(r0, scale);
  }
  EXPECT_EQ(closer, 0u) << "a site closer than a Voronoi vertex's own sites";
  for (const auto& e : v.edges)
    for (glm::dvec2 q : {e.a, e.b})
      EXPECT_NEAR(glm::distance(q, pts[e.site_left]), glm::distance(q, pts[e.site_right]), 1e-9 * scale);
  double area = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (v.cells[i].empty()) continue;
    EXPECT_GT(poly_area(v.cells[i]), 0);
    area += poly_area(v.cells[i]);
  }
  const glm::dvec2 d = v.box_max - v.box_min;
  EXPECT_NEAR(area, d.x * d.y, 1e-9 * d.x * d.y) << "cells must tile the box";
}

}  // namespace

TEST(DelaunayVoronoi, RandomFloatAndExact) {
  check_voronoi(rnd(300, 4), Accuracy::Float);
  check_voronoi(rnd(300, 4), Accuracy::Exact);
}

TEST(DelaunayVoronoi, GridIsCocircular) {
  std::vector<glm::dvec2> p;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) p.push_back({double(x), double(y)});
  check_voronoi(p, Accuracy::Exact);
}

TEST(DelaunayVoronoi, CollinearCellsAreStrips) {
  std::vector<glm::dvec2> p;
  for (int i = 0; i < 10; ++i) p.push_back({double(i), 2.0 * i});
  check_voronoi(p, Accuracy::Float);
}

TEST(DelaunayVoronoi, SinglePointAndDuplicates) {
  slv::qe::Mesh m;
  slv::algo::delaunay({{1, 1}, {1, 1}}, DelaunayType::DivideAndConquer, Accuracy::Float, false, m);
  const auto v = slv::algo::voronoi_from_delaunay(m, Accuracy::Float, 0.5);
  ASSERT_EQ(v.cells.size(), 2u);
  EXPECT_EQ(v.cells[0].size(), 4u);
  EXPECT_TRUE(v.cells[1].empty());
  EXPECT_TRUE(v.edges.empty());
}

TEST(VoronoiSiteSurfaces, HighestPlaneIsNearestSite) {
  const auto sites = rnd(40, 8, 3.0);
  const glm::dvec2 lo{-3.5, -3.5}, hi{3.5, 3.5};
  const auto s = slv::algo::voronoi_planes(sites, lo, hi);
  ASSERT_EQ(s.triangles.size(), 6 * sites.size());
  ASSERT_EQ(s.positions.size(), 4 * sites.size());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-3.4, 3.4);
  size_t wrong = 0;
  for (int k = 0; k < 2000; ++k) {
    const glm::dvec2 p{u(rng), u(rng)};
    // The plane of site i through its first triangle's three vertices, evaluated at p.
    size_t best = 0, nearest = 0;
    double bz = -INFINITY, bd = INFINITY, second = INFINITY;
    for (size_t i = 0; i < sites.size(); ++i) {
      const glm::dvec3 a(s.positions[4 * i]), b(s.positions[4 * i + 1]), c(s.positions[4 * i + 3]);
      const glm::dvec2 q = p - s.origin;
      const double z = a.z + (b.z - a.z) * (q.x - a.x) / (b.x - a.x) + (c.z - a.z) * (q.y - a.y) / (c.y - a.y);
      if (z > bz) { bz = z; best = i; }
      const double d = glm::distance(p, sites[i]);
      if (d < bd) { second = bd; bd = d; nearest = i; } else second = std::min(second, d);
    }
    if (second - bd > 1e-3) wrong += best != nearest;
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(s.colors[0], slv::algo::site_color(0));
  EXPECT_NE(slv::algo::site_color(0), slv::algo::site_color(1));
}

TEST(VoronoiSiteSurfaces, ConesDepthIsDistance) {
  const auto sites = rnd(10, 2);
  const glm::dvec2 lo{-1, -1}, hi{1, 1};
  const auto s = slv::algo::voronoi_cones(sites, lo, hi, 32);
  ASSERT_EQ(s.positions.size(), 33 * sites.size());
  ASSERT_EQ(s.triangles.size(), 3 * 32 * sites.size());
  for (size_t i = 0; i < sites.size(); ++i) {
    const glm::dvec3 apex(s.positions[33 * i]);
    EXPECT_NEAR(apex.x + s.origin.x, sites[i].x, 1e-6);
    EXPECT_NEAR(apex.y + s.origin.y, sites[i].y, 1e-6);
    EXPECT_EQ(apex.z, 0);
    for (int k = 1; k <= 32; ++k) {
      const glm::dvec3 r(s.positions[33 * i + k]);
      // Slope 1: depth equals the horizontal distance from the apex.
      EXPECT_NEAR(-r.z, glm::length(glm::dvec2(r.x - apex.x, r.y - apex.y)), 1e-4 * -r.z);
      // The rim lies beyond the box diagonal, so the cone covers the whole box.
      EXPECT_GT(-r.z, glm::length(hi - lo));
    }
  }
}

TEST(DelaunayRepair, SmallMotionFlipsToTheFreshTriangulation) {
  auto pts = rnd(1000, 6);
  slv::qe::Mesh m;
  slv::algo::delaunay(pts, DelaunayType::DivideAndConquer, Accuracy::Float, false, m);
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0, 1e-4);
  // Hull vertices stay put (so the boundary stays convex); the others jitter.
  std::vector<uint8_t> on_boundary(pts.size(), 0);
  for (slv::qe::Index ed = 0; ed < m.edge_capacity(); ++ed)
    if (m.edge_alive(ed) && m.is_boundary_edge(ed)) {
      on_boundary[m.org(slv::qe::primal(ed))] = 1;
      on_boundary[m.dest(slv::qe::primal(ed))] = 1;
    }
  size_t total_flips = 0, repairs = 0;
  for (int frame = 0; frame < 10; ++frame) {
    for (size_t i = 0; i < pts.size(); ++i)
      if (!on_boundary[i]) pts[i] += glm::dvec2{g(rng), g(rng)};
    slv::algo::RepairStats st;
    if (!slv::algo::repair_by_flips(m, pts, Accuracy::Float, &st)) {
      // A thin triangle inverted: refused, mesh untouched; the caller rebuilds.
      slv::algo::delaunay(pts, DelaunayType::DivideAndConquer, Accuracy::Float, false, m);
      continue;
    }
    ++repairs;
    total_flips += st.flips;
    EXPECT_TRUE(slv::qe::check_mesh(m).empty());
    slv::qe::Mesh fresh;
    slv::algo::delaunay(pts, DelaunayType::DivideAndConquer, Accuracy::Float, false, fresh);
    EXPECT_EQ(edge_ids(m), edge_ids(fresh)) << "frame " << frame;
    for (size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(m.position[i].x, pts[i].x);
  }
  EXPECT_GT(repairs, 3u);
  EXPECT_GT(total_flips, 0u);
}

TEST(DelaunayRepair, InversionIsRefused) {
  auto pts = rnd(200, 7);
  slv::qe::Mesh m;
  slv::algo::delaunay(pts, DelaunayType::Incremental, Accuracy::Float, true, m);
  const auto before = edge_ids(m);
  const auto pos_before = m.position;
  auto moved = pts;
  std::swap(moved[0], moved[1]);  // two far apart points exchange places
  std::swap(moved[2], moved[3]);
  EXPECT_FALSE(slv::algo::repair_by_flips(m, moved, Accuracy::Float));
  EXPECT_EQ(edge_ids(m), before);
  EXPECT_EQ(m.position, pos_before);
  moved.pop_back();
  EXPECT_FALSE(slv::algo::repair_by_flips(m, moved, Accuracy::Float)) << "size mismatch";
}

TEST(DelaunayRepair, MovingHullIsClosedByEars) {
  // Every point moves, hull points included: concave boundary corners appear and must
  // be closed so the result is again the Delaunay triangulation of the convex hull.
  auto pts = rnd(500, 12);
  slv::qe::Mesh m;
  slv::algo::delaunay(pts, DelaunayType::DivideAndConquer, Accuracy::Float, false, m);
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0, 1e-3);
  size_t repairs = 0, hull_changes = 0;
  for (int frame = 0; frame < 20; ++frame) {
    for (auto& p : pts) p += glm::dvec2{g(rng), g(rng)};
    const size_t before = m.facet_count();
    slv::algo::RepairStats st;
    if (!slv::algo::repair_by_flips(m, pts, Accuracy::Float, &st)) {
      slv::algo::delaunay(pts, DelaunayType::DivideAndConquer, Accuracy::Float, false, m);
      continue;
    }
    ++repairs;
    ASSERT_TRUE(slv::qe::check_mesh(m).empty());
    slv::qe::Mesh fresh;
    slv::algo::delaunay(pts, DelaunayType::DivideAndConquer, Accuracy::Float, false, fresh);
    EXPECT_EQ(edge_ids(m), edge_ids(fresh)) << "frame " << frame;
    EXPECT_EQ(m.facet_count(), fresh.facet_count());
    hull_changes += m.facet_count() != before;
    if (m.facet_count() != before) {
      EXPECT_GT(st.ears, 0u);
    }
    EXPECT_EQ(st.topology_changed(), st.flips > 0 || st.ears > 0);
  }
  EXPECT_GT(repairs, 0u);
  EXPECT_GT(hull_changes, 0u) << "the test should exercise the ear closing";
}
