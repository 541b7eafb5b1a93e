// Controlpoints along a sweep's path as a scene builds them (docs/nodes-sweep.md,
// "Controlpoints"): rotate's x and y tilt the section (the ring's plane measured against
// the tangent), rz interpolated between controls, a controlpoint's own crosssection
// blended towards its neighbours (ring radii exact, across the sweep's slices too), a
// section that cannot blend warned about and replaced, keys wrapping round a closed
// B-spline without a seam, key radii as geometry updates, and an unknown crosssection
// an error at its field.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "fake_engine.h"
#include "scene/nodes/sweep.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A straight path along x: every frame has t = (1, 0, 0).
const char* kLine = R"(
point a (0 0 0) endpoint point b (1 0 0) endpoint point c (2 0 0) endpoint
)";

const scene::SweepNode& sweep(SceneFixture& fx, const std::string& id) {
  return *static_cast<const scene::SweepNode*>(fx.scene->find_geometry(id));
}

glm::dvec3 ring_centre(const qe::Mesh& m, size_t ring, size_t nc) {
  glm::dvec3 c(0.0);
  for (size_t j = 0; j < nc; ++j) c += m.position[ring * nc + j] / double(nc);
  return c;
}

// The distance of every vertex of a ring from its centre (min and max).
std::pair<double, double> ring_radii(const qe::Mesh& m, size_t ring, size_t nc) {
  const glm::dvec3 c = ring_centre(m, ring, nc);
  double lo = 1e300, hi = 0;
  for (size_t j = 0; j < nc; ++j) {
    const double r = glm::length(m.position[ring * nc + j] - c);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return {lo, hi};
}

// The unit normal of a ring's plane (three of its points).
glm::dvec3 ring_normal(const qe::Mesh& m, size_t ring, size_t nc) {
  const glm::dvec3 p0 = m.position[ring * nc], p1 = m.position[ring * nc + nc / 4],
                   p2 = m.position[ring * nc + nc / 2];
  return glm::normalize(glm::cross(p1 - p0, p2 - p0));
}

}  // namespace

TEST(SweepControls, RotateXAndYTiltTheSectionsPlane) {
  SceneFixture fx;
  fx.load(std::string(kLine) + R"(
controlpoint ca point a rotate (0 { ry } 0) endcontrolpoint
controlpoint cc point c rotate ({ rx } 0 0) endcontrolpoint
polyline pl pointlist ( ca cc ) endpolyline
crosssection cs type circle radius 0.2 slices 8 endcrosssection
sweep sw path pl endpath crosssection cs endcrosssection slices 2 endsweep
)");
  FakeEngine eng;
  eng.vars["ry"] = "30";
  eng.vars["rx"] = "50";
  fx.frame(&eng);
  ASSERT_EQ(fx.diags.error_count(), 0u) << fx.diags.format_all();
  const qe::Mesh& m = *sweep(fx, "sw").mesh();
  const glm::dvec3 t(1, 0, 0);
  auto tilt_deg = [&](size_t ring) { return std::acos(std::abs(glm::dot(ring_normal(m, ring, 8), t))) * 180 / kPi; };
  EXPECT_NEAR(tilt_deg(0), 30, 1e-9);
  EXPECT_NEAR(tilt_deg(2), 50, 1e-9);
  // The middle ring (the sweep's slices split the segment): rx 25, ry 15, interpolated:
  // cos(tilt) = cos 25 cos 15.
  EXPECT_NEAR(std::cos(tilt_deg(1) * kPi / 180), std::cos(25 * kPi / 180) * std::cos(15 * kPi / 180), 1e-12);
  // A tilt keeps the ring's size: a circle stays a circle of radius 0.2 (rotation only).
  const auto [lo, hi] = ring_radii(m, 1, 8);
  EXPECT_NEAR(lo, 0.2, 1e-12);
  EXPECT_NEAR(hi, 0.2, 1e-12);
  // Moving the slider: a geometry update.
  eng.vars["rx"] = "100";
  fx.frame(&eng);
  EXPECT_EQ(sweep(fx, "sw").stats().topology_builds, 1u);
  EXPECT_EQ(sweep(fx, "sw").stats().geometry_updates, 1u);
  EXPECT_EQ(fx.located(Severity::Warning, "by 90 degrees or more at 1 samples").size(), 1u) << fx.diags.format_all();
}

TEST(SweepControls, RotateZIsInterpolatedAboutThePath) {
  SceneFixture fx;
  fx.load(std::string(kLine) + R"(
controlpoint ca point a endcontrolpoint
controlpoint cc point c rotate (0 0 720) endcontrolpoint
polyline pl pointlist ( ca cc ) endpolyline
crosssection cs type circle radius 0.2 slices 8 endcrosssection
sweep sw path pl endpath crosssection cs endcrosssection slices 16 endsweep
)");
  fx.frame();
  const qe::Mesh& m = *sweep(fx, "sw").mesh();
  // 17 rings; ring i turned by 720 i / 16 degrees about x (two turns, not none).
  ASSERT_EQ(m.vertex_count(), 17u * 8u);
  const glm::dvec3 v0 = m.position[0] - ring_centre(m, 0, 8);
  for (size_t i = 0; i <= 16; ++i) {
    const glm::dvec3 v = m.position[i * 8] - ring_centre(m, i, 8);
    const double turned = std::atan2(glm::dot(glm::cross(v0, v), glm::dvec3(1, 0, 0)), glm::dot(v0, v)) * 180 / kPi;
    double want = std::fmod(720.0 * double(i) / 16, 360.0);
    if (want > 180) want -= 360;
    EXPECT_NEAR(std::abs(turned), std::abs(want), 1e-9) << "ring " << i;
  }
  const glm::dvec3 q = m.position[2 * 8] - ring_centre(m, 2, 8);  // 90 degrees
  EXPECT_NEAR(glm::dot(q, v0), 0, 1e-12);
}

TEST(SweepControls, OwnCrossSectionsBlendAlongThePath) {
  SceneFixture fx;
  fx.load(std::string(kLine) + R"(
crosssection thin type circle radius 0.1 slices 8 endcrosssection
crosssection mid type circle radius 0.2 slices 8 endcrosssection
crosssection fat type circle radius { r } slices 8 endcrosssection
controlpoint ca point a crosssection thin endcontrolpoint
controlpoint cc point c crosssection fat endcontrolpoint
polyline pl pointlist ( ca b cc ) endpolyline
sweep sw path pl endpath crosssection mid endcrosssection slices 2 endsweep
)");
  FakeEngine eng;
  eng.vars["r"] = "0.4";
  fx.frame(&eng);
  ASSERT_EQ(fx.diags.error_count(), 0u) << fx.diags.format_all();
  EXPECT_EQ(fx.diags.warning_count(), 0u) << fx.diags.format_all();
  const qe::Mesh& m = *sweep(fx, "sw").mesh();
  ASSERT_EQ(m.vertex_count(), 5u * 8u);  // 2 segments split in 2
  // thin, half-way to the plain point's (the sweep's) mid, mid, half-way to fat, fat.
  const double want[] = {0.1, 0.15, 0.2, 0.3, 0.4};
  for (size_t i = 0; i < 5; ++i) {
    const auto [lo, hi] = ring_radii(m, i, 8);
    EXPECT_NEAR(lo, want[i], 1e-12) << "ring " << i;
    EXPECT_NEAR(hi, want[i], 1e-12) << "ring " << i;
  }
  // The key's radius is a geometry input of the sweep.
  eng.vars["r"] = "0.6";
  fx.frame(&eng);
  EXPECT_NEAR(ring_radii(m, 4, 8).first, 0.6, 1e-12);
  EXPECT_NEAR(ring_radii(m, 3, 8).first, 0.4, 1e-12);
  EXPECT_EQ(sweep(fx, "sw").stats().topology_builds, 1u);
  EXPECT_EQ(sweep(fx, "sw").stats().geometry_updates, 1u);
}

TEST(SweepControls, TheSweepsTransformShapesTheKeysToo) {
  SceneFixture fx;
  fx.load(std::string(kLine) + R"(
crosssection unit type circle radius 1 slices 6 endcrosssection
crosssection big type circle radius 3 slices 6 endcrosssection
controlpoint cc point c crosssection big endcontrolpoint
polyline pl pointlist ( a b cc ) endpolyline
sweep sw path pl endpath crosssection unit transform scale (0.1 0.1 1) endtransform endcrosssection endsweep
)");
  fx.frame();
  const qe::Mesh& m = *sweep(fx, "sw").mesh();
  EXPECT_NEAR(ring_radii(m, 0, 6).first, 0.1, 1e-12);
  EXPECT_NEAR(ring_radii(m, 2, 6).first, 0.3, 1e-12);
}

TEST(SweepControls, ASectionThatCannotBlendIsWarnedAndReplaced) {
  SceneFixture fx;
  fx.load(std::string(kLine) + R"(
crosssection mid type circle radius 0.2 slices 8 endcrosssection
crosssection ten type circle radius 0.5 slices 10 endcrosssection
point q0 (0 0 0) endpoint point q1 (1 0 0) endpoint point q2 (1 1 0) endpoint
polyline prof pointlist ( q0 q1 q2 ) endpolyline
crosssection open type polyline prof endcrosssection
controlpoint ca point a crosssection ten endcontrolpoint
controlpoint cc point c crosssection open endcontrolpoint
polyline pl pointlist ( ca b cc ) endpolyline
sweep sw path pl endpath crosssection mid endcrosssection endsweep
)");
  fx.frame();
  EXPECT_EQ(fx.diags.error_count(), 0u) << fx.diags.format_all();
  EXPECT_EQ(fx.located(Severity::Warning,
                       "controlpoint ca: its crosssection ten (10 points, closed) cannot blend with the sweep's "
                       "(8 points, closed")
                .size(),
            1u)
      << fx.diags.format_all();
  EXPECT_EQ(fx.located(Severity::Warning, "its crosssection open (3 points, open) cannot blend").size(), 1u);
  const qe::Mesh& m = *sweep(fx, "sw").mesh();
  ASSERT_EQ(m.vertex_count(), 3u * 8u);
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(ring_radii(m, i, 8).second, 0.2, 1e-12);
  fx.frame();  // said once
  EXPECT_EQ(fx.located(Severity::Warning, "cannot blend").size(), 2u);
}

TEST(SweepControls, KeysWrapRoundAClosedBSplineWithoutASeam) {
  SceneFixture fx;
  fx.load(R"(
point p0 (2 0 0) endpoint point p1 (0 2 0.5) endpoint point p2 (-2 0 0) endpoint point p3 (0 -2 -0.5) endpoint
crosssection thin type circle radius 0.1 slices 10 endcrosssection
crosssection star type star innerradius 0.2 outerradius 0.5 slices 5 endcrosssection
controlpoint c0 point p0 crosssection thin endcontrolpoint
controlpoint c1 point p1 crosssection star endcontrolpoint
controlpoint c2 point p2 crosssection thin endcontrolpoint
controlpoint c3 point p3 crosssection star endcontrolpoint
bsplinecurve loop order 4 controlpointlist ( c0 c1 c2 c3 ) closed 1 slices 40 endbsplinecurve
sweep sw path loop endpath crosssection thin endcrosssection slices 3 endsweep
)");
  fx.frame();
  ASSERT_EQ(fx.diags.error_count(), 0u) << fx.diags.format_all();
  const auto& s = sweep(fx, "sw").stats();
  EXPECT_EQ(s.vertices, 120u * 10u);  // 40 samples once each, split in 3
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(long(s.vertices) - long(s.edges) + long(s.facets), 0);
  EXPECT_EQ(s.genus, 1);
  const qe::Mesh& m = *sweep(fx, "sw").mesh();
  // Control k at ring 30 k (a quarter of the loop each): thin, star, thin, star.
  for (size_t k = 0; k < 4; ++k) {
    const auto [lo, hi] = ring_radii(m, 30 * k, 10);
    EXPECT_NEAR(lo, k % 2 ? 0.2 : 0.1, 1e-9) << "control " << k;
    EXPECT_NEAR(hi, k % 2 ? 0.5 : 0.1, 1e-9) << "control " << k;
  }
  // The last ring is a tenth of the way from star (c3) back to thin (c0): no seam.
  const auto [lo, hi] = ring_radii(m, 119, 10);
  EXPECT_NEAR(lo, 0.1 + (0.2 - 0.1) / 30, 1e-9);
  EXPECT_NEAR(hi, 0.1 + (0.5 - 0.1) / 30, 1e-9);
}

TEST(SweepControls, UnknownCrossSectionIsAnErrorAtItsField) {
  SceneFixture fx;
  fx.load(std::string(kLine) + "controlpoint ca point a\n  crosssection nowhere endcontrolpoint\n"
                               "polyline pl pointlist ( ca b c ) endpolyline\n"
                               "crosssection cs type circle endcrosssection\n"
                               "sweep sw path pl endpath crosssection cs endcrosssection endsweep\n");
  fx.frame();
  const std::vector<std::string> e = fx.located(Severity::Error, "unknown crosssection 'nowhere'");
  ASSERT_EQ(e.size(), 1u) << fx.diags.format_all();
  EXPECT_EQ(e[0], "4:16 controlpoint ca: unknown crosssection 'nowhere'");
  EXPECT_EQ(sweep(fx, "sw").stats().vertices, 3u * 8u);  // the sweep still draws, with its own section
}
