// The generalface CDT: exact counts, constraints, local Delaunay, area, both algorithms,
// degenerate input and clear errors.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "gf_test_util.h"

using namespace gft;
using slv::algo::GeneralFaceResult;
using slv::algo::triangulate_general_face;

namespace {

GeneralFaceResult run(GeneralFaceInput in, int type, slv::qe::Mesh& m) {
  in.type = type;
  return triangulate_general_face(in, m);
}

void expect_valid_cdt(const GeneralFaceInput& in, const slv::qe::Mesh& m, size_t triangles) {
  const CdtCheck c = check_cdt(in, m);
  for (auto& p : c.problems) ADD_FAILURE() << p;
  EXPECT_EQ(c.triangles, triangles);
  EXPECT_NEAR(c.area, face_area(in), 1e-12 * std::max(1.0, face_area(in)));
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (auto& x : v) s += x + "\n";
  return s;
}

}  // namespace

TEST(GeneralFaceCdt, SeedAnnulusHasNineTriangles) {
  for (int type : {-1, 3, 0}) {
    slv::qe::Mesh m;
    const auto r = run(annulus(), type, m);
    ASSERT_TRUE(r.ok()) << joined(r.errors);
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    expect_valid_cdt(annulus(), m, 5 + 4 + 2 * 1 - 2);
    EXPECT_EQ(r.stats.triangles, 9u);
    EXPECT_EQ(m.vertex_count(), 9u);
    const auto topo = slv::qe::topology(m);
    EXPECT_EQ(topo.holes, 2u);  // outer boundary loop and the hole
    EXPECT_EQ(topo.edges, 9u + 9u);  // E = V + F - chi: 9 + 9 - 0 (an annulus)
  }
}

TEST(GeneralFaceCdt, MonotoneAndInsertionAgreeOnRandomFacesWithHoles) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const GeneralFaceInput in = random_face(seed, 40 + 30 * seed, 1 + seed % 3, 7 + seed);
    slv::qe::Mesh a, b;
    const auto ra = run(in, -1, a), rb = run(in, 3, b);
    ASSERT_TRUE(ra.ok() && rb.ok()) << joined(ra.errors) << joined(rb.errors);
    EXPECT_EQ(ra.stats.algorithm, "y-monotone");
    EXPECT_EQ(rb.stats.algorithm.rfind("delaunay+insertion (", 0), 0u) << rb.stats.algorithm;
    const size_t n = total_points(in), h = in.contours.size();
    expect_valid_cdt(in, a, n + 2 * h - 2);
    expect_valid_cdt(in, b, n + 2 * h - 2);
    EXPECT_EQ(triangle_keys(a), triangle_keys(b)) << "seed " << seed;
    EXPECT_GT(ra.stats.monotone_pieces, 1u);
  }
}

TEST(GeneralFaceCdt, EveryDelaunayTypeAndRandomOrderGiveTheSameCdt) {
  const GeneralFaceInput in = random_face(11, 60, 2, 9);
  slv::qe::Mesh ref;
  ASSERT_TRUE(run(in, -1, ref).ok());
  const auto keys = triangle_keys(ref);
  for (int type = 0; type <= 5; ++type) {
    for (bool rnd : {false, true}) {
      GeneralFaceInput j = in;
      j.randomize = rnd;
      slv::qe::Mesh m;
      const auto r = run(j, type, m);
      ASSERT_TRUE(r.ok());
      EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);  // the terrain algorithm was used
      EXPECT_EQ(r.stats.algorithm.find("built-in"), std::string::npos) << r.stats.algorithm;
      EXPECT_EQ(triangle_keys(m), keys) << "type " << type << " random " << rnd;
    }
  }
}

TEST(GeneralFaceCdt, AxisAlignedGridOfHolesWithCocircularPoints) {
  // Many exactly cocircular quadruples (squares): still a valid CDT, same count.
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = 1 + 2.5 * i, y = 1 + 2.5 * j;
      in.contours.push_back(loop({{x, y}, {x, y + 1}, {x + 1, y + 1}, {x + 1, y}}));
    }
  for (int type : {-1, 3}) {
    slv::qe::Mesh m;
    ASSERT_TRUE(run(in, type, m).ok());
    expect_valid_cdt(in, m, total_points(in) + 2 * in.contours.size() - 2);
  }
}

TEST(GeneralFaceCdt, CollinearConsecutiveVerticesStayVertices) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {0, 2}, {0, 1}});
  for (int type : {-1, 3}) {
    slv::qe::Mesh m;
    const auto r = run(in, type, m);
    ASSERT_TRUE(r.ok()) << joined(r.errors);
    expect_valid_cdt(in, m, 8 - 2);
  }
}

TEST(GeneralFaceCdt, HorizontalEdgesAndEqualYVertices) {
  // Staircase: many vertices share y values (the sweep's tie-break matters).
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {4, 0}, {4, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}, {1, 4}, {0, 4}});
  in.contours.push_back(loop({{0.5, 0.5}, {0.5, 1.5}, {1.5, 1.5}, {1.5, 0.5}}));
  for (int type : {-1, 3}) {
    slv::qe::Mesh m;
    ASSERT_TRUE(run(in, type, m).ok());
    expect_valid_cdt(in, m, 10 + 4 + 2 - 2);
  }
}

TEST(GeneralFaceCdt, RepeatedPointsAreRemovedWithAWarning) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {0, 0}, {2, 0}, {2, 2}, {2, 2}, {2, 2}, {0, 2}, {0, 0}});
  slv::qe::Mesh m;
  const auto r = run(in, -1, m);
  ASSERT_TRUE(r.ok()) << joined(r.errors);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("repeated"), std::string::npos) << r.warnings[0];
  EXPECT_EQ(r.stats.removed_points, 4u);
  EXPECT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(r.stats.triangles, 2u);
  expect_valid_cdt(in, m, 2);
}

TEST(GeneralFaceCdt, ZeroAreaSpikeIsRemoved) {
  // (2,1) -> (3,1) -> (2,1): a needle of zero area sticking out of the square.
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {2, 0}, {2, 1}, {3, 1}, {2, 1}, {2, 2}, {0, 2}});
  for (int type : {-1, 3}) {
    slv::qe::Mesh m;
    const auto r = run(in, type, m);
    ASSERT_TRUE(r.ok()) << joined(r.errors);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_EQ(m.vertex_count(), 5u);  // (3,1) and the second (2,1) gone
    EXPECT_EQ(r.stats.triangles, 3u);
    EXPECT_NEAR(r.stats.area, 4.0, 1e-15);
  }
}

TEST(GeneralFaceCdt, HoleTouchingTheOuterContourAtAVertex) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 2}});
  in.contours.push_back(loop({{0, 2}, {2, 3}, {2, 1}}));  // clockwise, shares (0,2)
  for (int type : {-1, 3}) {
    slv::qe::Mesh m;
    const auto r = run(in, type, m);
    ASSERT_TRUE(r.ok()) << joined(r.errors);
    EXPECT_EQ(m.vertex_count(), 7u);  // the shared point is one vertex
    // The boundary is one closed walk of 8 corners: 8 - 2 triangles.
    const CdtCheck c = check_cdt(in, m);
    for (auto& p : c.problems) ADD_FAILURE() << p;
    EXPECT_EQ(c.triangles, 6u);
    EXPECT_NEAR(c.area, 16.0 - 2.0, 1e-12);
    if (type == -1) {
      EXPECT_NE(joined(r.warnings).find("touch"), std::string::npos);
    }
  }
}

TEST(GeneralFaceCdt, WrongWindingIsRepairedWithAWarning) {
  GeneralFaceInput in = annulus();
  std::reverse(in.outer.begin(), in.outer.end());
  std::reverse(in.contours[0].begin(), in.contours[0].end());
  slv::qe::Mesh m;
  const auto r = run(in, -1, m);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.stats.reversed_contours, 2u);
  EXPECT_EQ(r.warnings.size(), 2u) << joined(r.warnings);
  expect_valid_cdt(in, m, 9);
}

TEST(GeneralFaceCdt, IslandInsideAHoleByNestingDepth) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  in.contours.push_back(loop({{2, 2}, {2, 8}, {8, 8}, {8, 2}}));  // hole
  in.contours.push_back(loop({{4, 4}, {6, 4.5}, {5.5, 6}}));     // island, ccw
  for (int type : {-1, 3}) {
    slv::qe::Mesh m;
    const auto r = run(in, type, m);
    ASSERT_TRUE(r.ok()) << joined(r.errors);
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    // Annulus of 8 points (8 triangles) plus the island triangle.
    EXPECT_EQ(r.stats.triangles, 9u);
    const double island = 0.5 * std::abs((6 - 4) * (6 - 4) - (4.5 - 4) * (5.5 - 4));
    EXPECT_NEAR(r.stats.area, 100 - 36 + island, 1e-12);
  }
}

TEST(GeneralFaceCdt, SelfIntersectionNamesTheContourAndThePoint) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {2, 2}, {2, 0}, {0, 3}});
  slv::qe::Mesh m;
  const auto r = run(in, -1, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("outer contour intersects itself at (1.2 1.2)"), std::string::npos) << r.errors[0];
  EXPECT_EQ(m.vertex_count(), 0u);
}

TEST(GeneralFaceCdt, CrossingContoursNameBothContours) {
  GeneralFaceInput in = annulus();
  in.contours.push_back(loop({{1.5, -1.5}, {3, -1.2}, {3, -1.8}}));  // pokes out of the outer
  slv::qe::Mesh m;
  const auto r = run(in, -1, m);
  ASSERT_FALSE(r.ok());
  const std::string& e = r.errors[0];
  EXPECT_NE(e.find("the outer contour"), std::string::npos) << e;
  EXPECT_NE(e.find("contour 2"), std::string::npos) << e;
  EXPECT_NE(e.find("intersect at (2 -1."), std::string::npos) << e;
}

TEST(GeneralFaceCdt, VertexOnAnotherContoursEdgeIsAnError) {
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  in.contours.push_back(loop({{2, 0}, {1, 1}, {3, 1}}));
  slv::qe::Mesh m;
  const auto r = run(in, 3, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("(2 0)"), std::string::npos) << r.errors[0];
}

TEST(GeneralFaceCdt, BadInputGivesClearErrors) {
  slv::qe::Mesh m;
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {1, 0}});
  auto r = run(in, -1, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("at least 3 points"), std::string::npos);
  in.outer = loop({{0, 0}, {1, 0}, {2, 0}});
  r = run(in, -1, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("zero area"), std::string::npos) << r.errors[0];
  in.outer = loop({{0, 0}, {1, 0}, {NAN, 1}});
  r = run(in, -1, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("finite"), std::string::npos);
  in = annulus();
  r = run(in, 9, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("type 9"), std::string::npos);
}

TEST(GeneralFaceCdt, ThreeDimensionalInputIsTriangulatedInItsPlane) {
  const glm::dmat4 T = glm::translate(glm::dmat4(1), dvec3(1, -2, 5)) *
                       glm::rotate(glm::dmat4(1), 0.7, glm::normalize(dvec3(1, 2, 0.5)));
  GeneralFaceInput in = annulus();
  auto xf = [&](std::vector<dvec3>& l) { for (auto& p : l) p = dvec3(T * glm::dvec4(p, 1)); };
  xf(in.outer);
  for (auto& h : in.contours) xf(h);
  const dvec3 normal = glm::normalize(dvec3(T * glm::dvec4(0, 0, 1, 0)));
  for (int type : {-1, 3}) {
    slv::qe::Mesh m;
    const auto r = run(in, type, m);
    ASSERT_TRUE(r.ok()) << joined(r.errors);
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    EXPECT_EQ(r.stats.triangles, 9u);
    EXPECT_NEAR(r.stats.area, face_area(annulus()), 1e-12);
    // Positions are the input points; every facet faces along the plane's normal.
    for (auto& t : triangles_of(m)) {
      const dvec3 n = glm::cross(m.position[t[1]] - m.position[t[0]], m.position[t[2]] - m.position[t[0]]);
      EXPECT_GT(glm::dot(glm::normalize(n), normal), 1 - 1e-9);
    }
  }
  // A point off the plane is reported.
  in.contours[0][1] += 0.01 * normal;
  slv::qe::Mesh m;
  const auto r = run(in, -1, m);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("1 point(s) lie off"), std::string::npos) << r.warnings[0];
}

TEST(GeneralFaceCdt, NaiveAccuracyStillTriangulates) {
  GeneralFaceInput in = random_face(5, 80, 2, 10);
  in.accuracy = slv::geom::Accuracy::FloatNaive;
  slv::qe::Mesh m;
  const auto r = run(in, -1, m);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.stats.triangles, total_points(in) + 2 * in.contours.size() - 2);
}

TEST(GeneralFaceCdt, RandomGarbageNeverCrashes) {
  // Random polygons (mostly self-intersecting) and random holes, in all accuracies:
  // either a clear error or a valid CDT, never a crash or a hang.
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> coord(-5, 5), len(3, 9);
  size_t ok = 0, refused = 0;
  for (int trial = 0; trial < 300; ++trial) {
    GeneralFaceInput in;
    const int n = len(rng);
    for (int i = 0; i < n; ++i) in.outer.emplace_back(coord(rng), coord(rng), 0);
    if (trial % 3 == 0) {
      std::vector<dvec3> h;
      for (int i = 0; i < 3; ++i) h.emplace_back(coord(rng) * 0.3, coord(rng) * 0.3, 0);
      in.contours.push_back(h);
    }
    in.accuracy = static_cast<slv::geom::Accuracy>(trial % 3);
    for (int type : {-1, 3}) {
      in.type = type;
      slv::qe::Mesh m;
      const auto r = triangulate_general_face(in, m);
      if (!r.ok()) {
        ++refused;
        EXPECT_EQ(m.vertex_count(), 0u);
        continue;
      }
      ++ok;
      const CdtCheck c = check_cdt(in, m);
      if (in.accuracy == slv::geom::Accuracy::FloatNaive) continue;
      for (auto& p : c.problems) {
        // Repaired input (a spike removed, a degenerate hole ignored, with a warning)
        // no longer has every input edge: those checks apply to clean input only.
        if (!r.warnings.empty() && p.rfind("contour", 0) == 0) continue;
        ADD_FAILURE() << "trial " << trial << " type " << type << ": " << p << "\n" << joined(r.warnings);
      }
    }
  }
  EXPECT_GT(ok, 20u);
  EXPECT_GT(refused, 100u);
}

TEST(GeneralFaceCdt, CrossingOfALongDiagonalEdgeIsFoundOnAFineGrid) {
  // Many small holes make the crossing-check grid fine; the outer contour's long
  // hypotenuse runs diagonally through it, and one hole pokes across it.
  GeneralFaceInput in;
  in.outer = loop({{0, 0}, {100, 0}, {0, 100}});
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j + i < 28; ++j) {
      const double x = 2 + 3 * i, y = 2 + 3 * j;
      in.contours.push_back(loop({{x, y}, {x, y + 1}, {x + 1, y + 1}, {x + 1, y}}));
    }
  slv::qe::Mesh m;
  auto r = run(in, -1, m);
  ASSERT_TRUE(r.ok()) << joined(r.errors);
  EXPECT_EQ(r.stats.triangles, total_points(in) + 2 * in.contours.size() - 2);
  in.contours.push_back(loop({{49.2, 49.2}, {50.4, 50.2}, {50.2, 50.4}}));  // x + y crosses 100
  r = run(in, -1, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("the outer contour"), std::string::npos) << r.errors[0];
  EXPECT_NE(r.errors[0].find("contour " + std::to_string(in.contours.size())), std::string::npos) << r.errors[0];
}
