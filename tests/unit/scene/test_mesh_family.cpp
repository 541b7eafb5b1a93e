// The mesh-family nodes as a scene builds them: the issue acceptance cases at node
// level (merging, boundary reports, dual, mirror, subdivision counts, offsets, hull,
// terrain, generalface).
#include <gtest/gtest.h>

#include <set>

#include "fake_engine.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {

// One unit square (z = 0.5 plane, facing +z) instanced six times as the faces of a cube.
std::string cube_scene(bool leave_one_out, const std::string& container = "subdivision",
                       const std::string& fields = "") {
  std::string s = R"(
point a (-0.5 -0.5 0.5) endpoint point b (0.5 -0.5 0.5) endpoint
point c (0.5 0.5 0.5) endpoint point d (-0.5 0.5 0.5) endpoint
face sq (a b c d) endface
object oSquare (sq) endobject
)";
  s += container + " C\n" + fields + "\n";
  s += "  instance oSquare id top endinstance\n";
  s += "  instance oSquare id bottom rotate (1 0 0) (180) endinstance\n";
  s += "  instance oSquare id front rotate (1 0 0) (90) endinstance\n";
  s += "  instance oSquare id back rotate (1 0 0) (-90) endinstance\n";
  s += "  instance oSquare id right rotate (0 1 0) (90) endinstance\n";
  if (!leave_one_out) s += "  instance oSquare id left rotate (0 1 0) (-90) endinstance\n";
  s += "end" + container + "\n";
  return s;
}

const scene::NodeStats& stats(SceneFixture& fx, const std::string& id) {
  return fx.scene->find_geometry(id)->stats();
}

}  // namespace

TEST(MeshFamily, CubeFromOneSquareMergesClosed) {
  SceneFixture fx;
  fx.load(cube_scene(false, "subdivision", "subdivisions 0"));
  fx.frame();
  const auto& s = stats(fx, "C");
  EXPECT_EQ(s.vertices, 8u);
  EXPECT_EQ(s.edges, 12u);
  EXPECT_EQ(s.facets, 6u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.genus, 0);
  EXPECT_EQ(fx.diags.warning_count(), 0u) << fx.diags.format_all();
}

TEST(MeshFamily, CubeWithAFaceLeftOutHasFourBoundaryEdgesReportedAndDrawn) {
  SceneFixture fx;
  fx.load(cube_scene(true, "subdivision", "subdivisions 0"));
  scene::Frame f = fx.frame();
  EXPECT_EQ(stats(fx, "C").boundary_edges, 4u);
  bool warned = false;
  for (const Diagnostic& d : fx.diags.all())
    if (d.severity == Severity::Warning && d.message.find("subdivision C") != std::string::npos &&
        d.message.find("4 boundary edges") != std::string::npos)
      warned = true;
  EXPECT_TRUE(warned) << fx.diags.format_all();
  size_t red_segments = 0;
  for (const auto& o : f.windows.at(0).views.at(0).overlays)
    if (o.kind == scene::OverlayKind::Boundary) {
      red_segments += o.lines.points.size() / 2;
      EXPECT_FALSE(o.lines.on_top);  // depth-tested: drawn where the boundary is visible
      EXPECT_GT(o.lines.color.r, 0.9f);
    }
  EXPECT_EQ(red_segments, 4u);
}

TEST(MeshFamily, DualOfCubeIsOctahedronAndBack) {
  SceneFixture fx;
  fx.load(cube_scene(false, "dual") + "dual D2 instance C endinstance enddual\n");
  fx.frame();
  const auto& d1 = stats(fx, "C");
  EXPECT_EQ(d1.vertices, 6u);
  EXPECT_EQ(d1.edges, 12u);
  EXPECT_EQ(d1.facets, 8u);
  const auto& d2 = stats(fx, "D2");
  EXPECT_EQ(d2.vertices, 8u);
  EXPECT_EQ(d2.edges, 12u);
  EXPECT_EQ(d2.facets, 6u);
}

TEST(MeshFamily, MirrorReversesEveryFacetKeepingVertices) {
  SceneFixture fx;
  fx.load(cube_scene(false, "mirror"));
  fx.frame();
  const scene::FacetSet& m = fx.scene->find_geometry("C")->output().facets;
  const qe::Mesh* ctrl_src = nullptr;
  (void)ctrl_src;
  ASSERT_EQ(m.facet_count(), 6u);
  // Every facet of the mirror is a cube face wound clockwise seen from outside.
  for (size_t f = 0; f < m.facet_count(); ++f) {
    glm::dvec3 p0 = m.positions[m.facet_vertices[m.facet_start[f]]];
    glm::dvec3 p1 = m.positions[m.facet_vertices[m.facet_start[f] + 1]];
    glm::dvec3 p2 = m.positions[m.facet_vertices[m.facet_start[f] + 2]];
    glm::dvec3 n = glm::cross(p1 - p0, p2 - p1);
    glm::dvec3 centre = (p0 + p2) * 0.5;
    EXPECT_LT(glm::dot(n, centre), 0.0) << "facet " << f;
  }
}

TEST(MeshFamily, MirroredInstanceKeepsTheMergedMeshOriented) {
  SceneFixture fx;
  // Two halves of a cube, the second placed by a mirroring scale: still closed.
  fx.load(R"(
point a (-0.5 -0.5 0.5) endpoint point b (0.5 -0.5 0.5) endpoint
point c (0.5 0.5 0.5) endpoint point d (-0.5 0.5 0.5) endpoint
point e (-0.5 -0.5 0) endpoint point g (0.5 -0.5 0) endpoint
point h (0.5 0.5 0) endpoint point k (-0.5 0.5 0) endpoint
face top (a b c d) endface
face s1 (e g b a) endface face s2 (g h c b) endface
face s3 (h k d c) endface face s4 (k e a d) endface
object half (top s1 s2 s3 s4) endobject
subdivision C
  instance half id upper endinstance
  instance half id lower scale (1 1 -1) endinstance
endsubdivision
)");
  fx.frame();
  const auto& s = stats(fx, "C");
  EXPECT_EQ(s.vertices, 12u);  // the z = 0 ring is shared
  EXPECT_EQ(s.facets, 10u);
  EXPECT_EQ(s.boundary_edges, 0u) << fx.diags.format_all();
}

TEST(MeshFamily, SubdivisionLevelsAndPositionOnlyUpdates) {
  SceneFixture fx;
  fx.load(R"(
point pXp ( {expr x} 0 0) endpoint point pXn (-1 0 0) endpoint
point pYp (0 1 0) endpoint point pYn (0 -1 0) endpoint
point pZp (0 0 1) endpoint point pZn (0 0 -1) endpoint
face f1 (pXp pYp pZp) endface face f2 (pYp pXn pZp) endface
face f3 (pXn pYn pZp) endface face f4 (pYn pXp pZp) endface
face f5 (pYp pXp pZn) endface face f6 (pXn pYp pZn) endface
face f7 (pYn pXn pZn) endface face f8 (pXp pYn pZn) endface
object oOct (f1 f2 f3 f4 f5 f6 f7 f8) endobject
subdivision S type { t } subdivisions { n } instance oOct endinstance endsubdivision
)");
  FakeEngine eng;
  eng.vars = {{"expr x", "1"}, {"t", "3"}, {"n", "2"}};
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "S").facets, 128u);  // Loop: 8 * 4^2
  EXPECT_EQ(stats(fx, "S").topology_builds, 1u);
  double before = stats(fx, "S").bbox_max.x;
  eng.vars["expr x"] = "1.5";  // a control point moves
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "S").topology_builds, 1u);
  EXPECT_EQ(stats(fx, "S").geometry_updates, 1u);
  EXPECT_GT(stats(fx, "S").bbox_max.x, before + 0.1);
  eng.vars["t"] = "5";  // type change rebuilds
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "S").topology_builds, 2u);
  EXPECT_EQ(stats(fx, "S").facets, 96u);  // Catmull-Clark: 24 quads then 96
  eng.vars["t"] = "117";  // an unimplemented 2015 scheme: Catmull-Clark with a warning
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "S").facets, 96u);
  bool warned = false;
  for (const Diagnostic& d : fx.diags.all())
    if (d.message.find("not implemented by slideview; using Catmull-Clark") != std::string::npos) warned = true;
  EXPECT_TRUE(warned);
}

// Too many levels: one warning, naming the cap that applies, and the result at that
// level (not a second cap with another number from the subdivider underneath). The
// facet budget's wording is tested on cap_subdivision_levels (test_bad_input.cpp): a
// scene reaching it refines to 2M-8M facets, too slow for a unit test.
TEST(MeshFamily, SubdivisionLevelCapWarnsOnceWithItsReason) {
  // 6 facets: 8 levels (393216 facets) fit in 8M; the level cap applies
  {
    SceneFixture fx;
    fx.load(cube_scene(false, "subdivision", "subdivisions 14"));
    fx.frame();
    const auto w = fx.located(Severity::Warning, "");
    ASSERT_EQ(w.size(), 1u) << fx.diags.format_all();
    EXPECT_NE(w[0].find("14 subdivisions are more than the 8 slideview makes; using 8"), std::string::npos) << w[0];
    EXPECT_EQ(stats(fx, "C").facets, 6u << 16);
  }
}

TEST(MeshFamily, OffsetHeightOnlyUpdatesPositions) {
  SceneFixture fx;
  fx.load(cube_scene(false, "offset", "type SLF_OFFSET_ANGULAR height { h } width 0.1"));
  FakeEngine eng;
  eng.vars["h"] = "0.2";
  fx.frame(&eng);
  const auto& s = stats(fx, "C");
  EXPECT_EQ(s.vertices, 16u);  // two shells of the cube
  EXPECT_EQ(s.facets, 12u);
  EXPECT_EQ(s.topology_builds, 1u);
  double before = s.bbox_max.x;
  eng.vars["h"] = "0.4";
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "C").topology_builds, 1u);
  EXPECT_EQ(stats(fx, "C").geometry_updates, 1u);
  EXPECT_GT(stats(fx, "C").bbox_max.x, before);
}

TEST(MeshFamily, ConvexHullOfPointsFromTcl) {
  SceneFixture fx;
  fx.load(R"(
point p0 (0 0 0) endpoint point p1 (1 0 0) endpoint point p2 (0 1 0) endpoint
point p3 (0 0 1) endpoint point p4 (0.1 0.1 0.1) endpoint point p5 (1 0 0) endpoint
convexhull H (p0 p1 p2 p3 p4 p5) endconvexhull
)");
  fx.frame();
  const auto& s = stats(fx, "H");
  EXPECT_EQ(s.vertices, 4u);
  EXPECT_EQ(s.edges, 6u);
  EXPECT_EQ(s.facets, 4u);
  EXPECT_EQ(s.genus, 0);
}

TEST(MeshFamily, TerrainTrianglesAndMovingPointsRepairByFlips) {
  SceneFixture fx;
  fx.load(R"(
point a (0 0 0.1) endpoint point b (1 0 0.2) endpoint point c (1 1 0.3) endpoint
point d (0 1 0.4) endpoint point e ({ ex } 0.45 1.0) endpoint
terrain T (a b c d e) endterrain
)");
  FakeEngine eng;
  eng.vars["ex"] = "0.5";
  fx.frame(&eng);
  // n = 5 points, h = 4 on the hull: 2n - h - 2 = 4 triangles.
  EXPECT_EQ(stats(fx, "T").facets, 4u);
  EXPECT_DOUBLE_EQ(stats(fx, "T").bbox_max.z, 1.0);  // heights restored
  eng.vars["ex"] = "0.55";
  fx.frame(&eng);
  EXPECT_EQ(stats(fx, "T").topology_builds, 1u);
  EXPECT_EQ(stats(fx, "T").geometry_updates, 1u);
  double repairs = 0;
  for (auto& [k, v] : stats(fx, "T").extra)
    if (k == "delaunay_flip_repairs") repairs = v;
  EXPECT_EQ(repairs, 1.0);
}

TEST(MeshFamily, SeedAnnulusHasNineTriangles) {
  SceneFixture fx;
  fx.load(R"(
point p0_0 ( 2 3 0 ) endpoint point p0_1 ( 0 2 0 ) endpoint point p0_2 ( -2 3 0 ) endpoint
point p0_3 ( -2 -2 0 ) endpoint point p0_4 ( 2 -2 0 ) endpoint
point p1_0 ( 1 -1 0 ) endpoint point p1_1 ( -0.9 -0.9 0 ) endpoint
point p1_2 ( -1 1 0 ) endpoint point p1_3 ( 1.1 1.1 0 ) endpoint
generalface G ( p0_0 p0_1 p0_2 p0_3 p0_4 )
  contour ( p1_0 p1_1 p1_2 p1_3 )
  offsets { n } offsetmin 0.1 offsetmax 0.4 drawoffset 1
endgeneralface
)");
  FakeEngine eng;
  eng.vars["n"] = "2";
  fx.frame(&eng);
  EXPECT_FALSE(fx.diags.has_errors()) << fx.diags.format_all();
  const auto& s = stats(fx, "G");
  EXPECT_EQ(s.facets, 9u);  // n + 2h - 2 = 9 + 2 - 2
  eng.vars["n"] = "4";  // only the offsets change: re-traced from the cached diagram
  fx.frame(&eng);
  double builds = -1, traces = -1;
  for (auto& [k, v] : stats(fx, "G").extra) {
    if (k == "voronoi_builds") builds = v;
    if (k == "offset_traces") traces = v;
  }
  EXPECT_EQ(builds, 1.0);
  EXPECT_EQ(traces, 6.0);  // 2 + 4 distances
  EXPECT_EQ(stats(fx, "G").topology_builds, 1u);
}
