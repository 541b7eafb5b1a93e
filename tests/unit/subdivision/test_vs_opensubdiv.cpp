// Catmull-Clark and Loop against OpenSubdiv (Far, uniform, EDGE_ONLY by default) on the
// feature shapes at levels 1-4: every vertex within 1e-6 of the oracle relative to the
// bounding-box diagonal, matched one to one by nearest neighbour.
#include <gtest/gtest.h>

#include "algorithms/subdivision/subdivision.h"
#include "osd_oracle.h"
#include "shapes.h"

#include <glm/glm.hpp>

namespace slv {
namespace {

using algo::BoundaryInterpolation;
using algo::Scheme;
using algo::Subdivider;

void expect_matches_osd(const test::Shape& shape, Scheme scheme, test::OsdScheme osd, int level,
                        BoundaryInterpolation bi = BoundaryInterpolation::EdgeOnly) {
  SCOPED_TRACE(shape.name + " level " + std::to_string(level));
  const qe::Mesh control = test::to_mesh(shape.soup);
  Subdivider s;
  s.rebuild(control, {scheme, level, bi});
  const auto ob = bi == BoundaryInterpolation::EdgeOnly        ? test::OsdBoundary::EdgeOnly
                  : bi == BoundaryInterpolation::EdgeAndCorner ? test::OsdBoundary::EdgeAndCorner
                                                               : test::OsdBoundary::None;
  size_t osd_faces = 0;
  const auto oracle = test::osd_refine(shape.soup, osd, level, ob, &osd_faces);
  const double diag = test::bbox_diagonal(oracle);
  std::string why;
  const double d = test::max_matched_distance(s.result().position, oracle, 1e-3 * diag, &why);
  ASSERT_GE(d, 0.0) << why;
  EXPECT_LE(d, 1e-6 * diag);
  if (bi != BoundaryInterpolation::None) {
    EXPECT_EQ(s.result().facet_count(), osd_faces);
  }
}

TEST(SubdivisionVsOpenSubdiv, CatmullClarkFeatureShapes) {
  for (const auto& shape : test::catmark_shapes())
    for (int level = 1; level <= 4; ++level)
      expect_matches_osd(shape, Scheme::CatmullClark, test::OsdScheme::Catmark, level);
}

TEST(SubdivisionVsOpenSubdiv, LoopFeatureShapes) {
  for (const auto& shape : test::loop_shapes())
    for (int level = 1; level <= 4; ++level) expect_matches_osd(shape, Scheme::Loop, test::OsdScheme::Loop, level);
}

TEST(SubdivisionVsOpenSubdiv, EdgeAndCornerBoundary) {
  const test::Shape grid{"open_grid", test::open_grid(3)};
  for (int level = 1; level <= 3; ++level) {
    expect_matches_osd(grid, Scheme::CatmullClark, test::OsdScheme::Catmark, level, BoundaryInterpolation::EdgeAndCorner);
    const test::Shape tri{"open_tri_grid", test::triangulated(test::open_grid(3))};
    expect_matches_osd(tri, Scheme::Loop, test::OsdScheme::Loop, level, BoundaryInterpolation::EdgeAndCorner);
  }
}

// A pentagon and a triangle: 8 corners on 2 faces, four per face on average though no
// face is a quad. The fast rows must not take such a level for an all-quad one.
TEST(SubdivisionVsOpenSubdiv, MixedFacesAveragingFourCorners) {
  qe::PolygonSoup s;
  s.positions = {{0, 0, 0}, {2, 0, 0.1}, {2.5, 1.5, 0}, {1, 2.5, 0.2}, {-0.5, 1.5, 0}, {3.5, 0.5, 0.3}};
  s.add_facet({0, 1, 2, 3, 4});
  s.add_facet({1, 5, 2});
  const test::Shape shape{"pentagon_triangle", s};
  for (int level = 1; level <= 3; ++level) expect_matches_osd(shape, Scheme::CatmullClark, test::OsdScheme::Catmark, level);
}

// EDGE_ONLY and EDGE_AND_CORNER differ exactly at the grid's four corner vertices.
TEST(SubdivisionVsOpenSubdiv, BoundaryModesDiffer) {
  const qe::Mesh control = test::to_mesh(test::open_grid(3));
  Subdivider a, b;
  a.rebuild(control, {Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly});
  b.rebuild(control, {Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeAndCorner});
  ASSERT_EQ(a.result().vertex_count(), b.result().vertex_count());
  size_t moved = 0;
  for (size_t i = 0; i < a.result().vertex_count(); ++i)
    moved += glm::length(a.result().position[i] - b.result().position[i]) > 1e-9;
  EXPECT_GT(moved, 0u);
}

}  // namespace
}  // namespace slv
