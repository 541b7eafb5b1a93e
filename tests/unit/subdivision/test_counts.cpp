// Exact V/E/F of the seed's octahedron (V6 E12 F8) for every scheme at 0, 1, 2, 3 and
// 5 subdivisions, from each split's counting rule, and Euler characteristic 2.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/subdivision/subdivision.h"
#include "shapes.h"

#include <glm/glm.hpp>

namespace slv {
namespace {

using algo::Scheme;

struct Counts {
  size_t v, e, f;
};

// Counts after one step, from the counts before (closed meshes). `corners` is the sum
// of face sizes (2E on a closed mesh), only the dual needs it.
Counts step(Scheme s, Counts c, bool first_cc) {
  switch (s) {
    case Scheme::Triangle:
    case Scheme::Butterfly:
    case Scheme::Zorin:
    case Scheme::Loop:
      return {c.v + c.e, 2 * c.e + 3 * c.f, 4 * c.f};
    case Scheme::CatmullClark: {
      const size_t corners = 2 * c.e;  // every face of size k gives k quads
      (void)first_cc;
      return {c.v + c.e + c.f, 2 * c.e + corners, corners};
    }
    case Scheme::DooSabin: {
      const size_t corners = 2 * c.e;  // one vertex per corner, every vertex of valence 4
      return {corners, 2 * corners, c.f + c.e + c.v};
    }
    case Scheme::Sqrt3:
      return {c.v + c.f, c.e + 3 * c.f, 3 * c.f};
  }
  return c;
}

TEST(SubdivisionCounts, SeedOctahedronAllSchemes) {
  const qe::Mesh octa = test::to_mesh(test::octahedron());
  ASSERT_EQ(octa.vertex_count(), 6u);
  ASSERT_EQ(octa.edge_count(), 12u);
  ASSERT_EQ(octa.facet_count(), 8u);
  for (int si = 0; si <= 6; ++si) {
    const Scheme scheme = static_cast<Scheme>(si);
    for (int levels : {0, 1, 2, 3, 5}) {
      SCOPED_TRACE(std::string(algo::scheme_name(scheme)) + " x" + std::to_string(levels));
      Counts c{6, 12, 8};
      for (int l = 0; l < levels; ++l) c = step(scheme, c, l == 0);
      algo::Subdivider s;
      s.rebuild(octa, {scheme, levels, algo::BoundaryInterpolation::EdgeOnly});
      const qe::Mesh& m = s.result();
      EXPECT_EQ(m.vertex_count(), c.v);
      EXPECT_EQ(m.edge_count(), c.e);
      EXPECT_EQ(m.facet_count(), c.f);
      EXPECT_EQ(m.face_count(), m.facet_count()) << "closed input must give no holes";
      EXPECT_EQ(int64_t(m.vertex_count()) - int64_t(m.edge_count()) + int64_t(m.facet_count()), 2);
      EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
    }
  }
}

// Spot values worked by hand, so the counting rules above are themselves checked.
TEST(SubdivisionCounts, HandCheckedValues) {
  const qe::Mesh octa = test::to_mesh(test::octahedron());
  auto counts = [&](Scheme s, int l) {
    algo::Subdivider d;
    d.rebuild(octa, {s, l, algo::BoundaryInterpolation::EdgeOnly});
    return Counts{d.result().vertex_count(), d.result().edge_count(), d.result().facet_count()};
  };
  const Counts cc1 = counts(Scheme::CatmullClark, 1);
  EXPECT_EQ(cc1.v, 26u);  // 6 + 12 + 8
  EXPECT_EQ(cc1.f, 24u);
  const Counts loop2 = counts(Scheme::Loop, 2);
  EXPECT_EQ(loop2.v, 66u);  // 6 + 12 = 18, 18 + 48 = 66
  EXPECT_EQ(loop2.f, 128u);
  const Counts ds1 = counts(Scheme::DooSabin, 1);
  EXPECT_EQ(ds1.v, 24u);
  EXPECT_EQ(ds1.f, 26u);  // 8 + 12 + 6
  const Counts r3 = counts(Scheme::Sqrt3, 2);
  EXPECT_EQ(r3.v, 38u);  // 6 + 8 = 14, 14 + 24 = 38
  EXPECT_EQ(r3.f, 72u);
}

// Quads through triangle schemes: triangulated first, said once.
TEST(SubdivisionCounts, TriangleSchemesTriangulateAndWarn) {
  const qe::Mesh cube = test::to_mesh(test::cube());
  for (Scheme s : {Scheme::Triangle, Scheme::Butterfly, Scheme::Zorin, Scheme::Loop, Scheme::Sqrt3}) {
    algo::Subdivider d;
    d.rebuild(cube, {s, 1, algo::BoundaryInterpolation::EdgeOnly});
    ASSERT_EQ(d.warnings().size(), 1u);
    EXPECT_NE(d.warnings()[0].find("triangulated 6 non-triangle facets for "), std::string::npos) << d.warnings()[0];
    EXPECT_EQ(d.result().facet_count(), s == Scheme::Sqrt3 ? 36u : 48u);
  }
  algo::Subdivider cc;
  cc.rebuild(cube, {Scheme::CatmullClark, 1, algo::BoundaryInterpolation::EdgeOnly});
  EXPECT_TRUE(cc.warnings().empty());
  EXPECT_EQ(cc.result().facet_count(), 24u);
}

}  // namespace
}  // namespace slv

#include "quadedge/checks.h"

namespace slv {
namespace {

// The refined mesh is written straight into the quad-edge arrays (level_mesh.cpp):
// it must pass every kernel invariant, closed or open, for every scheme and mode.
TEST(SubdivisionCounts, ResultPassesKernelChecks) {
  const std::vector<qe::PolygonSoup> soups = {test::octahedron(), test::cube(), test::open_grid(3), test::genus2(),
                                              test::fan_disk(5), test::seed_tetrahedron()};
  for (const auto& soup : soups)
    for (int si = 0; si <= 6; ++si)
      for (auto bi : {algo::BoundaryInterpolation::None, algo::BoundaryInterpolation::EdgeOnly,
                      algo::BoundaryInterpolation::EdgeAndCorner})
        for (int l : {1, 2}) {
          algo::Subdivider d;
          d.rebuild(test::to_mesh(soup), {static_cast<Scheme>(si), l, bi});
          const auto problems = qe::check_mesh(d.result());
          ASSERT_TRUE(problems.empty()) << algo::scheme_name(static_cast<Scheme>(si)) << " x" << l << ": "
                                        << problems.front();
          const qe::Topology t = qe::topology(d.result());
          const qe::Topology t0 = qe::topology(test::to_mesh(soup));
          if (bi != algo::BoundaryInterpolation::None) {
            EXPECT_EQ(t.genus, t0.genus);
            EXPECT_EQ(t.holes, t0.holes);
          }
        }
}

// A hub of valence 200 whose rim vertices are numbered out of order: its half-edges
// form one big unsorted bucket in the control level's edge pairing (the comparison-sort
// branch of build_edges). Every edge must pair: no cut-open warning, exact counts.
TEST(SubdivisionCounts, HighValenceHubWithShuffledRimPairsEveryEdge) {
  constexpr uint32_t n = 200;
  std::vector<uint32_t> rim(n);  // rim vertex at angle i: index 1 + (i * 73) % n
  for (uint32_t i = 0; i < n; ++i) rim[i] = 1 + (i * 73) % n;
  qe::PolygonSoup s;
  s.positions.assign(n + 1, {0, 0, 0.5});
  for (uint32_t i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979 * i / n;
    s.positions[rim[i]] = {std::cos(a), std::sin(a), 0.0};
  }
  for (uint32_t i = 0; i < n; ++i) s.add_facet({0, rim[i], rim[(i + 1) % n]});
  algo::Subdivider d;
  d.rebuild(test::to_mesh(s), {Scheme::Loop, 1, algo::BoundaryInterpolation::EdgeOnly});
  EXPECT_TRUE(d.warnings().empty()) << d.warnings().front();
  const auto problems = qe::check_mesh(d.result());
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  // V = n + 1, E = 2n, F = n: one Loop step gives V + E vertices, 2E + 3F edges, 4F faces.
  const qe::Topology t = qe::topology(d.result());
  EXPECT_EQ(t.vertices, size_t(n + 1 + 2 * n));
  EXPECT_EQ(t.edges, size_t(2 * 2 * n + 3 * n));
  EXPECT_EQ(t.facets, size_t(4 * n));
  EXPECT_EQ(t.holes, size_t(1));
}

}  // namespace
}  // namespace slv
