// The sweep and crosssection nodes as a scene builds them (spec 3.18): counts of a
// circle swept along a polyline (open with caps, closed), twist as a geometry update,
// a star ribbon along an open polyline profile, a sweep as a container's input.
#include <gtest/gtest.h>

#include "fake_engine.h"
#include "scene/nodes/sweep.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {

const char* kSquarePath = R"(
point a (0 0 0) endpoint point b (2 0 0) endpoint point c (2 2 0) endpoint point d (0 2 0) endpoint
polyline pl pointlist ( a b c d ) endpolyline
)";

const scene::NodeStats& stats(SceneFixture& fx, const std::string& id) {
  return fx.scene->find_geometry(id)->stats();
}

long euler(const scene::NodeStats& s) {
  return long(s.vertices) - long(s.edges) + long(s.facets);
}

}  // namespace

TEST(SweepNode, CircleAlongAnOpenPolylineWithCapsIsClosed) {
  SceneFixture fx;
  fx.load(std::string(kSquarePath) + R"(
crosssection cs type circle radius 0.2 slices 12 endcrosssection
sweep sw
  path pl endpath
  crosssection cs begincap 1 endcap 1 endcrosssection
endsweep
)");
  fx.frame();
  const auto& s = stats(fx, "sw");
  // 4 rings of 12 plus 2 cap centres; 3 strips of 12 quads plus 2 x 12 cap triangles.
  EXPECT_EQ(s.vertices, 4u * 12u + 2u);
  EXPECT_EQ(s.facets, 3u * 12u + 24u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(euler(s), 2);
  EXPECT_EQ(s.topology_builds, 1u);
  EXPECT_EQ(fx.diags.error_count(), 0u) << fx.diags.format_all();
}

TEST(SweepNode, OpenWithoutCapsHasTwoBoundaryLoops) {
  SceneFixture fx;
  fx.load(std::string(kSquarePath) + R"(
crosssection cs type circle radius 0.2 slices 12 endcrosssection
sweep sw path pl endpath crosssection cs endcrosssection endsweep
)");
  fx.frame();
  const auto& s = stats(fx, "sw");
  EXPECT_EQ(s.vertices, 48u);
  EXPECT_EQ(s.facets, 36u);
  EXPECT_EQ(s.boundary_edges, 24u);
  EXPECT_EQ(euler(s), 0);
}

TEST(SweepNode, ClosedPathMakesATorus) {
  for (const char* how : {"path pl closed 1 endpath", "path loop endpath"}) {
    SCOPED_TRACE(how);
    SceneFixture fx;
    fx.load(std::string(kSquarePath) + R"(
polyline loop pointlist ( a b c d a ) endpolyline
crosssection cs type circle radius 0.2 slices 12 endcrosssection
sweep sw )" + how + R"( crosssection cs begincap 1 endcrosssection meshtype SLF_QUADRILATERALS endsweep
)");
    fx.frame();
    const auto& s = stats(fx, "sw");
    EXPECT_EQ(s.vertices, 48u);
    EXPECT_EQ(s.facets, 48u);  // 4 strips (the closing one too), no caps on a loop
    EXPECT_EQ(s.boundary_edges, 0u);
    EXPECT_EQ(euler(s), 0);
    EXPECT_EQ(s.genus, 1);
  }
}

TEST(SweepNode, TwistAndRadiusAreGeometryUpdates) {
  SceneFixture fx;
  fx.load(std::string(kSquarePath) + R"(
crosssection cs type circle radius { r } slices 8 endcrosssection
sweep sw path pl twist { t } endpath crosssection cs endcrosssection endsweep
)");
  FakeEngine eng;
  eng.vars["t"] = "0";
  eng.vars["r"] = "0.2";
  fx.frame(&eng);
  auto* sw = static_cast<scene::SweepNode*>(fx.scene->find_geometry("sw"));
  const glm::dvec3 before = sw->mesh()->position[3 * 8 + 2];
  eng.vars["t"] = "90";
  fx.frame(&eng);
  const glm::dvec3 after = sw->mesh()->position[3 * 8 + 2];
  EXPECT_GT(glm::length(after - before), 1e-3);  // the last ring turned
  eng.vars["r"] = "0.3";
  fx.frame(&eng);
  const auto& s = stats(fx, "sw");
  EXPECT_EQ(s.topology_builds, 1u);
  EXPECT_EQ(s.geometry_updates, 2u);
  EXPECT_EQ(sw->sweeper().stats().topology_builds, 1u);
  EXPECT_EQ(sw->sweeper().stats().geometry_updates, 2u);
  // slices is topology
  EXPECT_EQ(s.vertices, 32u);
}

TEST(SweepNode, SlicesIsTopology) {
  SceneFixture fx;
  fx.load(std::string(kSquarePath) + R"(
crosssection cs type circle radius 0.2 slices { n } endcrosssection
sweep sw path pl endpath crosssection cs endcrosssection slices { k } endsweep
)");
  FakeEngine eng;
  eng.vars["n"] = "6";
  eng.vars["k"] = "0";
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "sw").vertices, 24u);
  eng.vars["n"] = "10";
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "sw").vertices, 40u);
  eng.vars["k"] = "4";  // each of the 3 segments split in 4: 13 samples
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "sw").vertices, 130u);
  EXPECT_EQ(stats(fx, "sw").topology_builds, 3u);
}

TEST(SweepNode, StarAlongAPolylineProfileRibbon) {
  SceneFixture fx;
  fx.load(std::string(kSquarePath) + R"(
point q0 (-0.3 0 0) endpoint point q1 (0 0.2 0) endpoint point q2 (0.3 0 0) endpoint
polyline prof pointlist ( q0 q1 q2 ) endpolyline
crosssection star type star innerradius 0.1 outerradius 0.3 slices 5 endcrosssection
crosssection rib type polyline prof endcrosssection
sweep tube path pl endpath crosssection star endcap 1 begincap 1 endcrosssection endsweep
sweep ribbon path pl endpath crosssection rib endcrosssection meshtype SLF_TRIANGLES endsweep
)");
  fx.frame();
  const auto& t = stats(fx, "tube");
  EXPECT_EQ(t.vertices, 4u * 10u + 2u);
  EXPECT_EQ(euler(t), 2);
  const auto& r = stats(fx, "ribbon");
  EXPECT_EQ(r.vertices, 4u * 3u);
  EXPECT_EQ(r.facets, 3u * 2u * 2u);  // 3 strips x 2 section edges x 2 triangles
  EXPECT_EQ(euler(r), 1);             // a disc
  EXPECT_GT(r.boundary_edges, 0u);
  EXPECT_EQ(fx.diags.error_count(), 0u) << fx.diags.format_all();
}

TEST(SweepNode, SectionTransformAndDrawFlags) {
  SceneFixture fx;
  fx.load(std::string(kSquarePath) + R"(
crosssection cs type circle radius 1 slices 8 endcrosssection
sweep sw path pl endpath
  crosssection cs transform scale (0.1 0.1 1) endtransform endcrosssection
  drawpath 1 drawsweep 0
endsweep
)");
  fx.frame();
  const auto& s = stats(fx, "sw");
  EXPECT_LT(s.bbox_max.z, 0.11);  // radius 1 scaled to 0.1 in the section's plane
  EXPECT_GT(s.bbox_max.z, 0.07);
  const auto& out = fx.scene->find_geometry("sw")->output();
  EXPECT_FALSE(out.draw_surface);
  size_t path_lines = 0;
  for (const auto& o : out.overlays)
    if (o.kind == draw::OverlayKind::Other) path_lines += o.lines.points.size();
  EXPECT_EQ(path_lines, 6u);  // 3 segments
}

TEST(SweepNode, ASweepIsAContainersInput) {
  SceneFixture fx;
  fx.load(std::string(kSquarePath) + R"(
polyline loop pointlist ( a b c d a ) endpolyline
crosssection cs type circle radius 0.3 slices 6 endcrosssection
sweep sw path loop endpath crosssection cs endcrosssection endsweep
subdivision S subdivisions 1 instance sw endinstance endsubdivision
)");
  fx.frame();
  const auto& s = stats(fx, "S");
  EXPECT_EQ(s.facets, 4u * 6u * 4u);  // 24 quads, each split in 4
  EXPECT_EQ(s.genus, 1);
}

TEST(SweepNode, UnknownNamesAreErrors) {
  SceneFixture fx;
  fx.load("sweep sw path nopath endpath crosssection nocs endcrosssection endsweep\n");
  fx.frame();
  EXPECT_EQ(fx.diags.error_count(), 2u) << fx.diags.format_all();
  EXPECT_EQ(stats(fx, "sw").vertices, 0u);
}

TEST(SweepNode, BSplinePathWithControlpointScales) {
  SceneFixture fx;
  fx.load(R"(
point p0 (0 0 0) endpoint point p1 (1 0 0) endpoint point p2 (2 1 0) endpoint point p3 (3 1 0) endpoint
controlpoint c0 point p0 scale (1 1 1) endcontrolpoint
controlpoint c3 point p3 scale ({ s } { s } 1) endcontrolpoint
bsplinecurve bs order 3 controlpointlist ( c0 p1 p2 c3 ) slices 10 endbsplinecurve
crosssection cs type circle radius 0.1 slices 8 endcrosssection
sweep sw path bs endpath crosssection cs endcrosssection endsweep
)");
  FakeEngine eng;
  eng.vars["s"] = "1";
  fx.frame(&eng);
  const auto& s = stats(fx, "sw");
  EXPECT_EQ(s.vertices, 11u * 8u);  // the curve's 11 samples
  auto* sw = static_cast<scene::SweepNode*>(fx.scene->find_geometry("sw"));
  auto ring_radius = [&](size_t ring) {
    glm::dvec3 c(0.0);
    for (size_t j = 0; j < 8; ++j) c += sw->mesh()->position[ring * 8 + j] / 8.0;
    return glm::length(sw->mesh()->position[ring * 8] - c);
  };
  EXPECT_NEAR(ring_radius(10), 0.1, 1e-9);
  eng.vars["s"] = "3";  // the last controlpoint's scale: a geometry update
  fx.frame(&eng);
  EXPECT_NEAR(ring_radius(10), 0.3, 1e-9);
  EXPECT_NEAR(ring_radius(0), 0.1, 1e-9);
  EXPECT_EQ(s.topology_builds, 1u);
  EXPECT_EQ(s.geometry_updates, 1u);
  EXPECT_EQ(fx.diags.error_count(), 0u) << fx.diags.format_all();
}
