// The seed's tetrahedron (edge sharpness 0 / 2 / infinite, v1 a corner) through every
// scheme: no crash, a closed manifold result, and the infinitely sharp edge v1-v4 stays
// a straight crease: every refined edge still tagged infinite lies on the segment.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "algorithms/subdivision/subdivision.h"
#include "shapes.h"

namespace slv {
namespace {

using algo::BoundaryInterpolation;
using algo::Scheme;

double distance_to_segment(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec3 d = b - a;
  const double t = glm::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
  return glm::length(p - (a + t * d));
}

// The infinitely sharp chain's vertices: every edge with sharpness >= 10 in the result.
void expect_crease_on_segment(const qe::Mesh& m, glm::dvec3 a, glm::dvec3 b, size_t min_edges, const char* what) {
  size_t sharp = 0;
  for (qe::Index e = 0; e < m.edge_capacity(); ++e) {
    if (!m.edge_alive(e) || e >= m.edge_sharpness.size() || m.edge_sharpness[e] < 10.0f) continue;
    ++sharp;
    const qe::QEdge q = qe::primal(e);
    EXPECT_LE(distance_to_segment(m.position[m.org(q)], a, b), 1e-12) << what;
    EXPECT_LE(distance_to_segment(m.position[m.dest(q)], a, b), 1e-12) << what;
  }
  EXPECT_GE(sharp, min_edges) << what;
}

TEST(SubdivisionSharp, SeedTetrahedronEveryScheme) {
  const qe::PolygonSoup soup = test::seed_tetrahedron();
  const qe::Mesh control = test::to_mesh(soup);
  const glm::dvec3 v1 = soup.positions[0], v4 = soup.positions[3];
  for (int si = 0; si <= 6; ++si) {
    const Scheme s = static_cast<Scheme>(si);
    for (int l = 0; l <= 4; ++l) {
      SCOPED_TRACE(std::string(algo::scheme_name(s)) + " x" + std::to_string(l));
      algo::Subdivider d;
      d.rebuild(control, {s, l, BoundaryInterpolation::EdgeOnly});
      const qe::Mesh& m = d.result();
      EXPECT_TRUE(d.warnings().empty()) << d.warnings().front();
      EXPECT_EQ(m.face_count(), m.facet_count()) << "closed in, closed out";
      EXPECT_EQ(int64_t(m.vertex_count()) - int64_t(m.edge_count()) + int64_t(m.facet_count()), 2);
      for (const auto& p : m.position) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
      if (l == 0) continue;
      // The seed's v4 has one sharp edge (a dart), where OpenSubdiv's rules (which
      // Catmull-Clark and Loop follow, checked in test_vs_opensubdiv) move the crease
      // end; for those two the segment property is checked with v4 pinned as well.
      if (s == Scheme::CatmullClark || s == Scheme::Loop) continue;
      const size_t min_edges = s == Scheme::Sqrt3 ? 1 : s == Scheme::DooSabin ? 2 : (size_t(1) << l);
      expect_crease_on_segment(m, v1, v4, min_edges, algo::scheme_name(s));
    }
  }
  qe::PolygonSoup pinned = soup;
  pinned.vertex_corner = {1, 0, 0, 1};
  const qe::Mesh control2 = test::to_mesh(pinned);
  for (Scheme s : {Scheme::CatmullClark, Scheme::Loop})
    for (int l = 1; l <= 4; ++l) {
      algo::Subdivider d;
      d.rebuild(control2, {s, l, BoundaryInterpolation::EdgeOnly});
      expect_crease_on_segment(d.result(), v1, v4, size_t(1) << l, algo::scheme_name(s));
    }
}

// Semi-sharp sharpness decays by one per level: sharpness 2 is still tagged (1.0)
// after one level and gone after two.
TEST(SubdivisionSharp, SemiSharpDecays) {
  const qe::Mesh control = test::to_mesh(test::seed_tetrahedron());
  for (int l = 1; l <= 3; ++l) {
    algo::Subdivider d;
    d.rebuild(control, {Scheme::CatmullClark, l, BoundaryInterpolation::EdgeOnly});
    size_t semi = 0;
    for (qe::Index e = 0; e < d.result().edge_capacity(); ++e) {
      const float s = d.result().edge_sharpness[e];
      if (s > 0.0f && s < 10.0f) {
        ++semi;
        EXPECT_FLOAT_EQ(s, 2.0f - l);
      }
    }
    EXPECT_EQ(semi, l == 1 ? 2u : 0u);
  }
}

// A sharp crease makes a visible difference, and more sharpness pulls the surface
// closer to the crease edge.
TEST(SubdivisionSharp, SharpnessPullsTowardTheEdge) {
  const qe::PolygonSoup base = test::cube();
  double previous = 1e9;
  for (float s : {0.0f, 0.5f, 1.3f, 2.0f, 10.0f}) {
    qe::PolygonSoup soup = base;
    soup.edge_tags = {{0, 1, s}};
    algo::Subdivider d;
    d.rebuild(test::to_mesh(soup), {Scheme::CatmullClark, 4, BoundaryInterpolation::EdgeOnly});
    double best = 1e9;  // closest refined point to the edge midpoint (0, -1, -1)
    for (const auto& p : d.result().position) best = std::min(best, glm::length(p - glm::dvec3(0, -1, -1)));
    EXPECT_LT(best, previous) << "sharpness " << s;
    previous = best;
  }
}

// Doo-Sabin: boundaries follow Chaikin's rule (points at 1/4 and 3/4 of boundary edges).
TEST(SubdivisionSharp, DooSabinBoundaryIsChaikin) {
  const qe::PolygonSoup grid = test::open_grid(2);
  algo::Subdivider d;
  d.rebuild(test::to_mesh(grid), {Scheme::DooSabin, 1, BoundaryInterpolation::EdgeOnly});
  const qe::Mesh& m = d.result();
  size_t boundary = 0;
  for (qe::Index e = 0; e < m.edge_capacity(); ++e) {
    if (!m.edge_alive(e) || !m.is_boundary_edge(e)) continue;
    ++boundary;
  }
  // 8 boundary edges, 2 Chaikin points each, joined: 16 boundary edges after one step.
  EXPECT_EQ(boundary, 16u);
  const glm::dvec3 a = grid.positions[0], b = grid.positions[1];
  bool found = false;
  for (const auto& p : m.position) found |= glm::length(p - (0.75 * a + 0.25 * b)) < 1e-12;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace slv
