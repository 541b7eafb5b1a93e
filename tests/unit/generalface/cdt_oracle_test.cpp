// Our CDT (both algorithms) against CGAL's on inputs in general position.
#include <gtest/gtest.h>

#include "cgal_oracles.h"
#include "gf_test_util.h"

using namespace gft;

namespace {
CgalCdtResult oracle(const GeneralFaceInput& in) {
  std::vector<glm::dvec2> pts;
  std::vector<std::pair<size_t, size_t>> edges;
  for (size_t c = 0; c <= in.contours.size(); ++c) {
    const auto& l = c == 0 ? in.outer : in.contours[c - 1];
    const size_t s = pts.size();
    for (size_t i = 0; i < l.size(); ++i) {
      pts.emplace_back(l[i].x, l[i].y);
      edges.push_back({s + i, s + (i + 1) % l.size()});
    }
  }
  return cgal_cdt(pts, edges);
}
}  // namespace

TEST(GeneralFaceCdtOracle, SameTrianglesAsCgal) {
  std::vector<GeneralFaceInput> inputs{annulus()};
  for (unsigned seed = 1; seed <= 8; ++seed) inputs.push_back(random_face(seed, 30 + 25 * seed, seed % 4, 6 + seed));
  for (size_t k = 0; k < inputs.size(); ++k) {
    const auto expect = oracle(inputs[k]);
    for (int type : {-1, 3}) {
      GeneralFaceInput in = inputs[k];
      in.type = type;
      slv::qe::Mesh m;
      ASSERT_TRUE(slv::algo::triangulate_general_face(in, m).ok());
      const auto got = triangle_keys(m);
      EXPECT_EQ(got.size(), expect.inside) << "input " << k << " type " << type;
      EXPECT_TRUE(got == expect.triangles) << "input " << k << " type " << type;
    }
  }
}

TEST(GeneralFaceCdtOracle, IntegerGridPolygonsWithDegeneracies) {
  // Random orthogonal-ish polygons on a small integer grid: many collinear and
  // cocircular points. The CDT is then not unique, so compare counts and properties
  // (and CGAL's count), not triangles.
  std::mt19937 rng(99);
  int valid = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // A random star-shaped polygon with integer vertices.
    GeneralFaceInput in;
    const int n = 6 + trial % 20;
    std::vector<std::pair<double, dvec3>> ang;
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * (i + 0.45 * std::uniform_real_distribution<double>(-1, 1)(rng)) / n;
      const double r = 6 + std::uniform_int_distribution<int>(0, 5)(rng);
      ang.push_back({th, dvec3(std::round(r * std::cos(th)), std::round(r * std::sin(th)), 0)});
    }
    for (auto& a : ang) in.outer.push_back(a.second);
    if (trial % 2) in.contours.push_back(loop({{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}));
    slv::qe::Mesh a, b;
    in.type = -1;
    const auto ra = slv::algo::triangulate_general_face(in, a);
    in.type = 3;
    const auto rb = slv::algo::triangulate_general_face(in, b);
    ASSERT_EQ(ra.ok(), rb.ok()) << trial;
    if (!ra.ok()) continue;  // rounding made the star self-touching: both refuse
    ++valid;
    for (auto& p : check_cdt(in, a).problems) ADD_FAILURE() << "trial " << trial << " monotone: " << p;
    for (auto& p : check_cdt(in, b).problems) ADD_FAILURE() << "trial " << trial << " insertion: " << p;
    EXPECT_EQ(ra.stats.triangles, rb.stats.triangles) << trial;
    EXPECT_NEAR(ra.stats.area, rb.stats.area, 1e-9);
    EXPECT_EQ(ra.stats.triangles, oracle(in).inside) << trial;
  }
  EXPECT_GE(valid, 30);
}
