// The primitive nodes as a scene builds them: defaults, counts and closedness in the
// stats, a slider on a length as a geometry update (topology_builds stays 1), slices,
// caps and a range closing to a full turn as topology builds, clamps warned once, and
// primitives as container input (subdivision, dual, mirror, offset).
#include <gtest/gtest.h>

#include <cmath>

#include "fake_engine.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {

const scene::NodeStats& stats(SceneFixture& fx, const std::string& id) {
  return fx.scene->find_geometry(id)->stats();
}

}  // namespace

TEST(PrimitiveNodes, EveryShapeWithItsDefaults) {
  SceneFixture fx;
  fx.load(R"(
sphere S endsphere
cylinder Cy endcylinder
cone Co endcone
disk D enddisk
ring R endring
torus T endtorus
)");
  fx.frame();
  EXPECT_EQ(fx.diags.warning_count(), 0u) << fx.diags.format_all();
  struct Want {
    const char* id;
    size_t v, e, f, boundary;
    long genus;
  };
  const Want want[] = {
      {"S", 114, 240, 128, 0, 0},   // 16 x 8, two pole fans
      {"Cy", 32, 48, 16, 32, -1},   // an open tube, z 0..1
      {"Co", 17, 32, 16, 16, -1},   // an open cone, apex at z = 1
      {"D", 17, 32, 16, 16, -1},    // a fan
      {"R", 32, 48, 16, 32, -1},    // radii 0.5..1
      {"T", 128, 256, 128, 0, 1},   // 16 x 8
  };
  for (const Want& w : want) {
    SCOPED_TRACE(w.id);
    const scene::NodeStats& s = stats(fx, w.id);
    EXPECT_EQ(s.vertices, w.v);
    EXPECT_EQ(s.edges, w.e);
    EXPECT_EQ(s.facets, w.f);
    EXPECT_EQ(s.boundary_edges, w.boundary);
    EXPECT_EQ(s.genus, w.genus);
    EXPECT_EQ(s.topology_builds, 1u);
    ASSERT_NE(fx.scene->find_geometry(w.id)->mesh(), nullptr);
    EXPECT_FALSE(fx.scene->find_geometry(w.id)->output().buffers.positions.empty());
  }
  EXPECT_NEAR(stats(fx, "S").bbox_max.z, 1.0, 1e-12);
  EXPECT_NEAR(stats(fx, "S").bbox_min.z, -1.0, 1e-12);
  EXPECT_NEAR(stats(fx, "Cy").bbox_min.z, 0.0, 1e-12);
  EXPECT_NEAR(stats(fx, "Co").bbox_max.z, 1.0, 1e-12);
  EXPECT_NEAR(stats(fx, "T").bbox_max.x, 1.25, 1e-12);
  EXPECT_NEAR(stats(fx, "T").bbox_max.z, 0.25, 1e-12);
}

TEST(PrimitiveNodes, CorpusCylinderWithCapsIsClosed) {
  // plug.slf and Tetra_4ring_5hier.slf: radius, thetaslices, begincap 1, endcap 1.
  SceneFixture fx;
  fx.load("cylinder stem radius 0.5 thetaslices 24 begincap 1 endcap 1 endcylinder\n");
  fx.frame();
  const scene::NodeStats& s = stats(fx, "stem");
  EXPECT_EQ(s.vertices, 50u);
  EXPECT_EQ(s.facets, 24u + 48u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.genus, 0);
  EXPECT_NEAR(s.bbox_max.x, 0.5, 1e-12);
}

TEST(PrimitiveNodes, ARadiusSliderMovesVerticesOnly) {
  SceneFixture fx;
  fx.load("sphere ball radius { r } endsphere\n");
  FakeEngine eng;
  eng.vars["r"] = "1";
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "ball").topology_builds, 1u);
  const uint64_t topo = fx.scene->find_geometry("ball")->output().topology_version;
  eng.vars["r"] = "2";
  fx.frame(&eng);
  eng.vars["r"] = "0.5";
  fx.frame(&eng);
  const scene::NodeStats& s = stats(fx, "ball");
  EXPECT_EQ(s.topology_builds, 1u);
  EXPECT_EQ(s.geometry_updates, 2u);
  EXPECT_NEAR(s.bbox_max.z, 0.5, 1e-12);
  EXPECT_EQ(s.vertices, 114u);
  EXPECT_EQ(fx.scene->find_geometry("ball")->output().topology_version, topo);  // index buffers kept
  fx.frame(&eng);  // nothing changed: no evaluation
  EXPECT_EQ(stats(fx, "ball").geometry_updates, 2u);
}

TEST(PrimitiveNodes, SlicesAndCapsRebuildTheTopology) {
  SceneFixture fx;
  fx.load("cylinder C thetaslices { n } endcap { cap } endcylinder\n");
  FakeEngine eng;
  eng.vars = {{"n", "8"}, {"cap", "0"}};
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "C").vertices, 16u);
  eng.vars["n"] = "20";
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "C").topology_builds, 2u);
  EXPECT_EQ(stats(fx, "C").vertices, 40u);
  eng.vars["cap"] = "1";
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "C").topology_builds, 3u);
  EXPECT_EQ(stats(fx, "C").vertices, 41u);
  EXPECT_EQ(stats(fx, "C").boundary_edges, 20u);
  EXPECT_EQ(stats(fx, "C").geometry_updates, 0u);
}

TEST(PrimitiveNodes, ARangeSliderClosingTheTurnRebuilds) {
  SceneFixture fx;
  fx.load("torus bow majorradius 2.0 minorradius 0.2 thetamax { t } phislices 8 thetaslices 18 endtorus\n");
  FakeEngine eng;
  eng.vars["t"] = "60";
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "bow").vertices, 19u * 8);
  EXPECT_EQ(stats(fx, "bow").boundary_edges, 16u);
  eng.vars["t"] = "300";  // still open: positions only
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "bow").topology_builds, 1u);
  EXPECT_EQ(stats(fx, "bow").geometry_updates, 1u);
  eng.vars["t"] = "360";  // closes: the seam's column of vertices goes
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "bow").topology_builds, 2u);
  EXPECT_EQ(stats(fx, "bow").geometry_updates, 1u);
  EXPECT_EQ(stats(fx, "bow").vertices, 18u * 8);
  EXPECT_EQ(stats(fx, "bow").boundary_edges, 0u);
  EXPECT_EQ(stats(fx, "bow").genus, 1);
}

TEST(PrimitiveNodes, ClampsAndNegativeLengthsWarnOnce) {
  SceneFixture fx;
  fx.load("sphere S thetaslices 2 radius { r } endsphere\n");
  FakeEngine eng;
  eng.vars["r"] = "-1";
  fx.frame(&eng);
  eng.vars["r"] = "-2";
  fx.frame(&eng);
  EXPECT_EQ(fx.located(Severity::Warning, "sphere S: thetaslices 2 is below 3; using 3").size(), 1u)
      << fx.diags.format_all();
  EXPECT_EQ(fx.located(Severity::Warning, "sphere S: radius is negative; read as 0").size(), 1u)
      << fx.diags.format_all();
  EXPECT_EQ(stats(fx, "S").vertices, 3u * 7 + 2);
}

TEST(PrimitiveNodes, PrimitivesFeedContainers) {
  SceneFixture fx;
  fx.load(R"(
cylinder C thetaslices 8 begincap 1 endcap 1 endcylinder
sphere S thetaslices 8 phislices 4 endsphere
subdivision Sub type SLF_CATMULL_CLARK subdivisions 1 instance C endinstance endsubdivision
dual Du instance S endinstance enddual
mirror Mi instance S endinstance endmirror
offset Of height 0.1 width 0.05 instance S endinstance endoffset
)");
  fx.frame();
  EXPECT_FALSE(fx.diags.has_errors()) << fx.diags.format_all();
  EXPECT_EQ(fx.located(Severity::Warning, "boundary").size(), 0u) << fx.diags.format_all();
  // Catmull-Clark: every n-gon becomes n quads (8 side quads, 16 cap triangles).
  EXPECT_EQ(stats(fx, "Sub").facets, 8u * 4 + 16u * 3);
  EXPECT_EQ(stats(fx, "Sub").boundary_edges, 0u);
  // The dual of the 8 x 4 sphere: a vertex per facet, a facet per vertex.
  EXPECT_EQ(stats(fx, "Du").vertices, 32u);
  EXPECT_EQ(stats(fx, "Du").facets, 8u * 3 + 2);
  EXPECT_EQ(stats(fx, "Mi").facets, 32u);
  EXPECT_GT(stats(fx, "Of").facets, 32u);
}

TEST(PrimitiveNodes, CyclideIsStillParsedAndKept) {
  SceneFixture fx;
  fx.load("cyclide X radius 1 endcyclide\n");
  fx.frame();
  EXPECT_EQ(fx.located(Severity::Warning, "'cyclide' statements are parsed but not yet supported").size(), 1u)
      << fx.diags.format_all();
}
