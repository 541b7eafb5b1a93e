// The segment Voronoi diagram inside the face: equidistance, no closer site, the
// medial-axis structure of known shapes, the chord tolerance of arcs, the cones.
#include <gtest/gtest.h>

#include "cgal_oracles.h"
#include "gf_test_util.h"

using namespace gft;
using slv::algo::segment_voronoi;
using slv::algo::SegmentVoronoi;

namespace {

double extent(const GeneralFaceInput& in) {
  dvec2 lo(1e300), hi(-1e300);
  for (auto& p : in.outer) { lo = glm::min(lo, dvec2(p)); hi = glm::max(hi, dvec2(p)); }
  return std::max(hi.x - lo.x, hi.y - lo.y);
}

// Every polyline point: equidistant from the edge's two sites (1e-9 relative), no site
// closer, inside the face; chord midpoints of curved edges within the tolerance.
void check_diagram(const GeneralFaceInput& in, const SegmentVoronoi& vd) {
  ASSERT_TRUE(vd.errors.empty());
  const double ext = extent(in);
  size_t checked = 0;
  for (size_t k = 0; k < vd.edge_count(); ++k) {
    const auto& s0 = vd.sites[vd.he_site[2 * k]];
    const auto& s1 = vd.sites[vd.he_site[2 * k + 1]];
    const auto& pl = vd.edge_polyline[k];
    ASSERT_GE(pl.size(), 2u);
    EXPECT_EQ(pl.front(), vd.vertex_pos[vd.he_from[2 * k]]);
    EXPECT_EQ(pl.back(), vd.vertex_pos[vd.he_from[2 * k + 1]]);
    for (size_t i = 0; i < pl.size(); ++i) {
      const dvec2 x = pl[i];
      const double d0 = slv::algo::site_distance(s0, x), d1 = slv::algo::site_distance(s1, x);
      ASSERT_NEAR(d0, d1, 1e-9 * ext) << "edge " << k;
      for (const auto& s : vd.sites) ASSERT_GE(slv::algo::site_distance(s, x), d0 - 1e-9 * ext);
      // Inside, or on the contour (edges meet the boundary at vertices).
      EXPECT_TRUE(inside_face(in, x) || contour_distance(in, x) < 1e-9 * ext)
          << x.x << " " << x.y << " edge " << k << " dist " << contour_distance(in, x) << " sec " << int(vd.edge_secondary[k]);
      ++checked;
      if (i + 1 < pl.size() && vd.edge_curved[k]) {
        const dvec2 m = 0.5 * (x + pl[i + 1]);
        const double e = std::abs(slv::algo::site_distance(s0, m) - slv::algo::site_distance(s1, m));
        EXPECT_LE(e, 2.0 * vd.tolerance + 1e-12 * ext);
      }
    }
  }
  EXPECT_GT(checked, 0u);
  // Half-edges of a cell belong to that cell's site, and the cell lies on their left:
  // a point just left of a half-edge's middle is nearer its site than its twin's.
  for (size_t h = 0; h < 2 * vd.edge_count(); ++h) {
    const auto& pl = vd.edge_polyline[h / 2];
    if (vd.edge_secondary[h / 2]) continue;
    // A point on the curve (a sample of an arc; the middle of a straight edge) and the
    // direction of the half-edge there.
    if (vd.edge_curved[h / 2] && pl.size() < 3) continue;
    const size_t c = pl.size() / 2;
    const dvec2 on = pl.size() == 2 ? 0.5 * (pl[0] + pl[1]) : pl[c];
    dvec2 dir = pl.size() == 2 ? pl[1] - pl[0] : pl[c + 1] - pl[c - 1];
    if (h & 1) dir = -dir;
    const double L = glm::length(dir);
    if (L < 1e-6 * ext) continue;
    dir /= L;
    const dvec2 m = on + 1e-4 * L * dvec2(-dir.y, dir.x);
    const double mine = slv::algo::site_distance(vd.sites[vd.he_site[h]], m);
    const double other = slv::algo::site_distance(vd.sites[vd.he_site[h ^ 1]], m);
    EXPECT_LT(mine, other) << "half-edge " << h << " curved " << int(vd.edge_curved[h / 2]) << " n " << pl.size();
  }
}

size_t primary_edges(const SegmentVoronoi& vd) {
  size_t n = 0;
  for (size_t k = 0; k < vd.edge_count(); ++k) n += vd.edge_secondary[k] ? 0 : 1;
  return n;
}

}  // namespace

TEST(GeneralFaceVoronoi, RectangleMedialAxisHasFiveEdges) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  const SegmentVoronoi vd = segment_voronoi(in, 1e-3);
  check_diagram(in, vd);
  // Four corner bisectors and the middle segment from (1,1) to (3,1); no arcs.
  EXPECT_EQ(primary_edges(vd), 5u);
  for (size_t k = 0; k < vd.edge_count(); ++k) EXPECT_FALSE(vd.edge_curved[k]);
  bool middle = false;
  for (size_t k = 0; k < vd.edge_count(); ++k) {
    const dvec2 a = vd.edge_polyline[k].front(), b = vd.edge_polyline[k].back();
    middle = middle || (glm::length(a - dvec2(1, 1)) < 1e-9 && glm::length(b - dvec2(3, 1)) < 1e-9) ||
             (glm::length(b - dvec2(1, 1)) < 1e-9 && glm::length(a - dvec2(3, 1)) < 1e-9);
  }
  EXPECT_TRUE(middle);
}

TEST(GeneralFaceVoronoi, ConvexPolygonMedialAxisIsATreeOf2nMinus3Edges) {
  std::mt19937 rng(3);
  for (int n : {5, 9, 17}) {
    GeneralFaceInput in;
    in.outer = circle({0, 0}, 5, n, true, &rng, 0.0);
    // Jitter the angles a little (still convex) so the axis is in general position.
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * (i + 0.3 * std::uniform_real_distribution<double>(-1, 1)(rng)) / n;
      in.outer[i] = dvec3(5 * std::cos(th), 5 * std::sin(th), 0);
    }
    const SegmentVoronoi vd = segment_voronoi(in, 1e-3);
    check_diagram(in, vd);
    EXPECT_EQ(primary_edges(vd), size_t(2 * n - 3)) << n;
  }
}

TEST(GeneralFaceVoronoi, AnnulusHasParabolicArcsAroundReflexVertices) {
  const GeneralFaceInput in = annulus();
  const SegmentVoronoi vd = segment_voronoi(in, 1e-4);
  check_diagram(in, vd);
  size_t curved = 0;
  for (size_t k = 0; k < vd.edge_count(); ++k) curved += vd.edge_curved[k];
  EXPECT_GT(curved, 0u);
  // The reflex vertices: the outer's (0,2) and the four hole corners.
  size_t reflex = 0;
  for (const auto& s : vd.sites) reflex += (!s.is_segment && s.reflex) ? 1 : 0;
  EXPECT_EQ(reflex, 5u);
  // Tighter tolerance, more samples.
  const SegmentVoronoi fine = segment_voronoi(in, 1e-6);
  size_t a = 0, b = 0;
  for (auto& p : vd.edge_polyline) a += p.size();
  for (auto& p : fine.edge_polyline) b += p.size();
  EXPECT_GT(b, a);
  check_diagram(in, fine);
}

TEST(GeneralFaceVoronoi, RandomFacesWithHoles) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const GeneralFaceInput in = random_face(seed, 60, 2, 8);
    const SegmentVoronoi vd = segment_voronoi(in, 1e-3);
    check_diagram(in, vd);
    // Every site has a cell inside the face except convex vertices (their region of
    // nearest points inside the face is the vertex itself).
    for (size_t s = 0; s < vd.sites.size(); ++s) {
      const auto& site = vd.sites[s];
      if (site.is_segment || site.reflex) {
        EXPECT_FALSE(vd.cell_half_edges[s].empty()) << s;
      }
    }
  }
}

TEST(GeneralFaceVoronoi, CollinearVerticesAndErrors) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {2, 0}, {4, 0}, {4, 2}, {0, 2}});
  check_diagram(in, segment_voronoi(in, 1e-3));
  GeneralFaceInput bad;
  bad.outer = loop({{0, 0}, {2, 2}, {2, 0}, {0, 3}});
  const SegmentVoronoi vd = segment_voronoi(bad, 1e-3);
  ASSERT_FALSE(vd.errors.empty());
  EXPECT_EQ(vd.edge_count(), 0u);
}

TEST(GeneralFaceVoronoi, ConesHaveOnePiecePerSite) {
  const SegmentVoronoi vd = segment_voronoi(annulus(), 1e-3);
  const auto g = slv::algo::voronoi_cones(vd, 10.0, 24);
  const size_t points = 9, segments = 9;
  EXPECT_EQ(g.triangles.size() / 3, points * 24 + segments * 4);
  EXPECT_EQ(g.positions.size(), g.colors.size());
  for (uint32_t i : g.triangles) ASSERT_LT(i, g.positions.size());
  // Cone apexes at z = 0 on the sites, rims at depth -R.
  float zmin = 0, zmax = -1;
  for (auto& p : g.positions) { zmin = std::min(zmin, p.z); zmax = std::max(zmax, p.z); }
  EXPECT_FLOAT_EQ(zmin, -10.0f);
  EXPECT_FLOAT_EQ(zmax, 0.0f);
  // Tilted face: every vertex lies at distance R's slope below the plane, i.e. its
  // height below the plane equals its distance (within the plane) from its apex ring.
  GeneralFaceInput t = annulus();
  for (auto* l : {&t.outer, &t.contours[0]}) for (auto& p : *l) p.z = 0.5 * p.x - 0.25 * p.y + 2;
  const SegmentVoronoi tv = segment_voronoi(t, 1e-3);
  const auto tg = slv::algo::voronoi_cones(tv, 3.0, 16);
  const dvec3 n = glm::normalize(glm::cross(tv.axis_u, tv.axis_v));
  double hmin = 1e9, hmax = -1e9;
  for (auto& p : tg.positions) {
    const double h = glm::dot(dvec3(p) - tv.origin, n);
    hmin = std::min(hmin, h);
    hmax = std::max(hmax, h);
  }
  EXPECT_NEAR(hmin, -3.0, 1e-5);
  EXPECT_NEAR(hmax, 0.0, 1e-5);
  // The apex of the first vertex site is that input point.
  EXPECT_NEAR(glm::length(dvec3(tg.positions[0]) - tv.to3d(tv.sites[0].a)), 0.0, 1e-5);
}

TEST(GeneralFaceVoronoi, ThreeDimensionalFaceMapsBackIntoItsPlane) {
  GeneralFaceInput in = annulus();
  // Tilt the face: z = 0.5 x + 0.25 y + 1 (exactly planar).
  auto tilt = [](std::vector<dvec3>& l) { for (auto& p : l) p.z = 0.5 * p.x + 0.25 * p.y + 1; };
  tilt(in.outer);
  tilt(in.contours[0]);
  const SegmentVoronoi vd = segment_voronoi(in, 1e-3);
  ASSERT_TRUE(vd.errors.empty());
  EXPECT_GT(vd.edge_count(), 10u);
  for (const auto& pl : vd.edge_polyline)
    for (const dvec2 p : pl) {
      const dvec3 q = vd.to3d(p);
      EXPECT_NEAR(q.z, 0.5 * q.x + 0.25 * q.y + 1, 1e-9);
    }
  // Sites map back onto the input points.
  for (const auto& s : vd.sites) {
    if (s.is_segment) continue;
    const dvec3 q = vd.to3d(s.a);
    double best = 1e9;
    for (auto& p : in.outer) best = std::min(best, glm::length(p - q));
    for (auto& p : in.contours[0]) best = std::min(best, glm::length(p - q));
    EXPECT_LT(best, 1e-8);
  }
}

TEST(GeneralFaceVoronoi, SameVerticesAsCgalSegmentDelaunayGraph) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const GeneralFaceInput in = seed == 1 ? annulus() : random_face(seed, 30 + 10 * seed, seed % 3, 7);
    const SegmentVoronoi vd = segment_voronoi(in, 1e-3);
    ASSERT_TRUE(vd.errors.empty());
    const double ext = extent(in);
    // The diagram's own (snapped) sites as CGAL input.
    std::vector<dvec2> pts;
    std::map<std::pair<double, double>, size_t> id;
    for (const auto& s : vd.sites)
      if (!s.is_segment) { id[{s.a.x, s.a.y}] = pts.size(); pts.push_back(s.a); }
    std::vector<std::pair<size_t, size_t>> edges;
    for (const auto& s : vd.sites)
      if (s.is_segment) edges.push_back({id.at({s.a.x, s.a.y}), id.at({s.b.x, s.b.y})});
    const auto theirs = gft::cgal_sdg_voronoi_vertices(pts, edges);
    auto strictly_inside = [&](dvec2 p) { return inside_face(in, p) && contour_distance(in, p) > 1e-6 * ext; };
    auto near_any = [&](dvec2 p, const std::vector<dvec2>& set) {
      for (const dvec2& q : set) if (glm::length(p - q) < 1e-7 * ext) return true;
      return false;
    };
    size_t compared = 0;
    for (size_t v = 0; v < vd.vertex_pos.size(); ++v) {
      if (!strictly_inside(vd.vertex_pos[v])) continue;
      EXPECT_TRUE(near_any(vd.vertex_pos[v], theirs)) << "ours not in CGAL: " << vd.vertex_pos[v].x << " " << vd.vertex_pos[v].y;
      ++compared;
    }
    for (const dvec2& p : theirs) {
      if (!strictly_inside(p)) continue;
      EXPECT_TRUE(near_any(p, vd.vertex_pos)) << "CGAL not in ours: " << p.x << " " << p.y;
    }
    EXPECT_GT(compared, 5u);
  }
}
