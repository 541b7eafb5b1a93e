// Bad or degenerate input gives a clear warning or an empty result, never a crash:
// empty meshes, an open single facet through every scheme, levels out of range,
// NaN and negative sharpness, and a Moebius strip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "algorithms/subdivision/subdivision.h"
#include "shapes.h"

namespace slv {
namespace {

using algo::BoundaryInterpolation;
using algo::Scheme;

TEST(SubdivisionBadInput, EmptyMesh) {
  const qe::Mesh empty;
  for (int si = 0; si <= 6; ++si) {
    algo::Subdivider d;
    d.rebuild(empty, {static_cast<Scheme>(si), 3, BoundaryInterpolation::EdgeOnly});
    EXPECT_EQ(d.result().vertex_count(), 0u);
    EXPECT_EQ(d.result().facet_count(), 0u);
    d.update_positions({});
  }
}

TEST(SubdivisionBadInput, SingleOpenFacetEveryScheme) {
  for (const auto& soup : {test::triangulated(test::open_grid(1)), test::open_grid(1)}) {
    const qe::Mesh m = test::to_mesh(soup);
    for (int si = 0; si <= 6; ++si)
      for (auto bi : {BoundaryInterpolation::None, BoundaryInterpolation::EdgeOnly, BoundaryInterpolation::EdgeAndCorner}) {
        algo::Subdivider d;
        d.rebuild(m, {static_cast<Scheme>(si), 3, bi});
        for (const auto& p : d.result().position) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
        if (bi == BoundaryInterpolation::None) {
          // Every facet touches the boundary: OpenSubdiv makes them all holes.
          EXPECT_EQ(d.result().facet_count(), 0u) << algo::scheme_name(static_cast<Scheme>(si));
        } else {
          EXPECT_GT(d.result().facet_count(), 0u);
        }
      }
  }
}

TEST(SubdivisionBadInput, LevelsOutOfRange) {
  const qe::Mesh m = test::to_mesh(test::cube());
  algo::Subdivider d;
  d.rebuild(m, {Scheme::CatmullClark, -2, BoundaryInterpolation::EdgeOnly});
  ASSERT_EQ(d.warnings().size(), 1u);
  EXPECT_NE(d.warnings()[0].find("negative"), std::string::npos);
  EXPECT_EQ(d.result().facet_count(), 6u);
  const qe::Mesh quad = test::to_mesh(test::open_grid(1));
  d.rebuild(quad, {Scheme::CatmullClark, 99, BoundaryInterpolation::EdgeOnly});
  ASSERT_EQ(d.warnings().size(), 1u);
  EXPECT_NE(d.warnings()[0].find("too many"), std::string::npos);
  EXPECT_EQ(d.result().facet_count(), size_t(1) << 16);  // capped at 8 levels
}

TEST(SubdivisionBadInput, LevelCapByLevelsAndByFacets) {
  using algo::cap_subdivision_levels;
  // Within both caps: as asked (negative is 0; the subdivider warns about it).
  EXPECT_EQ(cap_subdivision_levels(6, 3).levels, 3);
  EXPECT_FALSE(cap_subdivision_levels(6, 3).by_facets);
  EXPECT_EQ(cap_subdivision_levels(6, -1).levels, 0);
  // 6 facets: 6 * 4^8 = 393216 fit in 8M, so the level cap stops 14.
  EXPECT_EQ(cap_subdivision_levels(6, 14).levels, 8);
  EXPECT_FALSE(cap_subdivision_levels(6, 14).by_facets);
  EXPECT_EQ(cap_subdivision_levels(0, 14).levels, 8);  // an empty control mesh
  // 4096 facets: 4^5 makes 4M, 4^6 would make 16M.
  EXPECT_EQ(cap_subdivision_levels(4096, 7).levels, 5);
  EXPECT_TRUE(cap_subdivision_levels(4096, 7).by_facets);
  EXPECT_EQ(cap_subdivision_levels(4096, 5).levels, 5);
  EXPECT_FALSE(cap_subdivision_levels(4096, 5).by_facets);
  // 123 facets: 123 * 4^8 = 8060928 is past 8M, so 7 levels; 122 * 4^8 fits.
  EXPECT_EQ(cap_subdivision_levels(123, 8).levels, 7);
  EXPECT_TRUE(cap_subdivision_levels(123, 8).by_facets);
  EXPECT_EQ(cap_subdivision_levels(122, 8).levels, 8);
  // More facets than the budget: the control mesh itself.
  EXPECT_EQ(cap_subdivision_levels(9'000'000, 2).levels, 0);
  EXPECT_TRUE(cap_subdivision_levels(9'000'000, 2).by_facets);
}

TEST(SubdivisionBadInput, NonFiniteAndNegativeSharpness) {
  qe::PolygonSoup soup = test::cube();
  soup.edge_tags = {{0, 1, std::numeric_limits<float>::quiet_NaN()},
                    {0, 2, -3.0f},
                    {0, 4, std::numeric_limits<float>::infinity()}};
  soup.vertex_sharpness = {std::numeric_limits<float>::quiet_NaN(), -1.0f, 0, 0, 0, 0, 0, 0};
  algo::Subdivider d, ref;
  d.rebuild(test::to_mesh(soup), {Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly});
  for (const auto& p : d.result().position) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
  // NaN and negative mean smooth; +inf means infinitely sharp.
  qe::PolygonSoup clean = test::cube();
  clean.edge_tags = {{0, 4, 10.0f}};
  ref.rebuild(test::to_mesh(clean), {Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly});
  EXPECT_EQ(d.result().position, ref.result().position);
}

TEST(SubdivisionBadInput, MoebiusStrip) {
  // A strip of 6 quads closed with a half twist: the builder cuts it open somewhere.
  qe::PolygonSoup s;
  const int n = 6;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, t = a / 2;
    for (int side = -1; side <= 1; side += 2) {
      const double r = 2 + 0.5 * side * std::cos(t);
      s.positions.push_back({r * std::cos(a), r * std::sin(a), 0.5 * side * std::sin(t)});
    }
  }
  for (int i = 0; i < n; ++i) {
    const uint32_t a0 = 2 * i, a1 = 2 * i + 1;
    const uint32_t b0 = i + 1 < n ? 2 * (i + 1) : 1, b1 = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    s.add_facet({a0, b0, b1, a1});
  }
  const qe::Mesh m = test::to_mesh(s);
  for (int si = 0; si <= 6; ++si) {
    algo::Subdivider d;
    d.rebuild(m, {static_cast<Scheme>(si), 2, BoundaryInterpolation::EdgeOnly});
    EXPECT_GT(d.result().facet_count(), 0u);
    for (const auto& p : d.result().position) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
  }
}

}  // namespace
}  // namespace slv
