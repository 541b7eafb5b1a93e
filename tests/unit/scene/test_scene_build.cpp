#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "scene/nodes/mesh.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::SceneFixture;

namespace {
const char* kTriangle = R"(
point a (0 0 0) endpoint  point b (1 0 0) endpoint  point c (0 1 0) endpoint
face f (a b c) endface
)";

const scene::DrawItem* item_of(const scene::Frame& f, const std::string& id) {
  for (const auto& w : f.windows)
    for (const auto& v : w.views)
      for (const auto& it : v.items)
        if (it.node_id == id) return &it;
  return nullptr;
}
}  // namespace

TEST(SceneBuild, DefaultViewDrawsUninstancedTopLevelNodes) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + R"(
object o1 (f) endobject
object o2 (f) endobject
group g instance o2 endinstance endgroup
)");
  scene::Frame f = fx.frame();
  ASSERT_EQ(f.windows.size(), 1u);
  ASSERT_EQ(f.windows[0].views.size(), 1u);
  const auto& items = f.windows[0].views[0].items;
  // o1 (not instanced) and g -> o2; o2 itself is instanced, so not a root.
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].node_id, "o1");
  EXPECT_EQ(items[1].node_id, "o2");
  EXPECT_EQ(f.windows[0].views[0].lights.size(), 2u);  // ambient + head light
  EXPECT_FALSE(fx.diags.has_errors());
}

TEST(SceneBuild, InnermostExplicitSurfaceWinsAndInheritDefersUpward) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + R"(
surface sGroup color (1 0 0) endsurface
surface sInst color (0 1 0) endsurface
surface sObj color (0 0 1) endsurface
object plain (f) endobject
object own (f) surface sObj endobject
group g
  surface sGroup
  instance plain id i1 endinstance
  instance plain id i2 surface sInst endinstance
  instance own id i3 surface sInst endinstance
endgroup
)");
  scene::Frame f = fx.frame();
  const auto& items = f.windows.at(0).views.at(0).items;
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].material.color, glm::vec3(1, 0, 0));  // the group's
  EXPECT_EQ(items[1].material.color, glm::vec3(0, 1, 0));  // the instance's beats the group's
  EXPECT_EQ(items[2].material.color, glm::vec3(0, 0, 1));  // the object's beats the instance's
}

TEST(SceneBuild, DefaultSurfaceAndShadingWhenEverythingInherits) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + "object o (f) endobject\n");
  scene::Frame f = fx.frame();
  const scene::DrawItem* it = item_of(f, "o");
  ASSERT_NE(it, nullptr);
  EXPECT_EQ(it->material.color, glm::vec3(0.5f));
  EXPECT_EQ(it->shading, scene::Shading::Flat);
  EXPECT_TRUE(it->solid);
}

TEST(SceneBuild, LodIsTheMinimumAlongThePath) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + R"(
object o (f) lod SLF_FULL endobject
object hidden (f) endobject
group g
  lod SLF_EDGES
  instance o endinstance
  instance hidden lod SLF_OFF endinstance
endgroup
)");
  scene::Frame f = fx.frame();
  const auto& items = f.windows.at(0).views.at(0).items;
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].node_id, "o");
  EXPECT_EQ(items[0].lod, scene::Lod::Edges);
}

TEST(SceneBuild, ShadingAndSolidFlags) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + R"(
object o (f) solid SLF_HOLLOW shading SLF_PHONG endobject
group g shading SLF_WIRE instance o endinstance endgroup
)");
  scene::Frame f = fx.frame();
  const scene::DrawItem* it = item_of(f, "o");
  ASSERT_NE(it, nullptr);
  EXPECT_EQ(it->shading, scene::Shading::Phong);  // the object's own beats the group's
  EXPECT_FALSE(it->solid);
}

TEST(SceneBuild, RenderStatementCameraPathAndLights) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + R"(
object o (f) endobject
group gWorld instance o translate (1 2 3) endinstance endgroup
camera cam projection SLF_PERSPECTIVE frustum (-0.5 -0.5 -10) (0.5 0.5 -0.1) endcamera
group gCam instance cam id iCam translate (0 0 5) endinstance endgroup
light amb type SLF_AMBIENT color (0.2 0.2 0.2) endlight
light sun type SLF_DIRECTIONAL endlight
group gLights
  instance sun id iSun lookat eye (0 0 0) target (-1 -1 -1) up (0 1 0) endlookat endinstance
endgroup
window win background (0.1 0.2 0.3) endwindow
viewport vp win origin (0 0) size (0.5 1) endviewport
render vp gCam.iCam.cam gWorld
  light amb
  light gLights.iSun.sun
endrender
)");
  scene::Frame f = fx.frame();
  EXPECT_FALSE(fx.diags.has_errors()) << fx.diags.format_all();
  ASSERT_EQ(f.windows.size(), 1u);
  EXPECT_EQ(f.windows[0].id, "win");
  EXPECT_EQ(f.windows[0].background, glm::vec3(0.1f, 0.2f, 0.3f));
  ASSERT_EQ(f.windows[0].views.size(), 1u);
  const scene::View& v = f.windows[0].views[0];
  EXPECT_FLOAT_EQ(v.w, 0.5f);
  EXPECT_NEAR(v.eye.z, 5.0f, 1e-6);
  EXPECT_FLOAT_EQ(v.znear, 0.1f);
  EXPECT_FLOAT_EQ(v.zfar, 10.0f);
  ASSERT_EQ(v.lights.size(), 2u);
  EXPECT_EQ(v.lights[0].type, scene::LightType::Ambient);
  EXPECT_EQ(v.lights[1].type, scene::LightType::Directional);
  glm::vec3 d = v.lights[1].direction;
  EXPECT_NEAR(glm::dot(d, glm::normalize(glm::vec3(-1, -1, -1))), 1.0f, 1e-5);
  ASSERT_EQ(v.items.size(), 1u);
  EXPECT_EQ(v.items[0].model[3], glm::vec4(1, 2, 3, 1));
}

TEST(SceneBuild, ForwardReferencesResolve) {
  SceneFixture fx;
  fx.load(R"(
group g instance o endinstance endgroup
object o (f) endobject
face f (a b c) endface
point a (0 0 0) endpoint  point b (1 0 0) endpoint  point c (0 1 0) endpoint
)");
  scene::Frame f = fx.frame();
  EXPECT_FALSE(fx.diags.has_errors()) << fx.diags.format_all();
  EXPECT_EQ(f.windows.at(0).views.at(0).items.size(), 1u);
}

TEST(SceneBuild, UnresolvedNamesAreDiagnosticsNamingTheStatement) {
  SceneFixture fx;
  fx.load(R"(
face f (a nope c) endface
point a (0 0 0) endpoint  point c (0 1 0) endpoint
object o (f missingface) surface sNone endobject
group g instance ghost endinstance endgroup
render vpX cam gWorld endrender
)");
  scene::Frame f = fx.frame();
  EXPECT_TRUE(fx.has_error_containing("face f: unknown point 'nope'"));
  EXPECT_TRUE(fx.has_error_containing("object o: unknown face 'missingface'"));
  EXPECT_TRUE(fx.has_error_containing("group g: instance of unknown node 'ghost'"));
  EXPECT_TRUE(fx.has_error_containing("render vpX: unknown viewport 'vpX'"));
  // Still a picture: the default view, since the only render statement is broken.
  EXPECT_EQ(f.windows.size(), 1u);
}

TEST(SceneBuild, SeedTetrahedronMeshTags) {
  SceneFixture fx;
  fx.load(R"(
mesh mTetra
  vertexproperty vpCorner type SLF_VERTEX_CORNER endvertexproperty
  vertex v1 ( 1 -1  1) vertexproperty vpCorner endvertex
  vertex v2 (-1  1  1) endvertex
  vertex v3 ( 1  1 -1) endvertex
  vertex v4 (-1 -1 -1) endvertex
  facet f1 (v2 v1 v3) endfacet
  facet f2 (v4 v3 v1) endfacet
  facet f3 (v3 v4 v2) endfacet
  facet f4 (v1 v2 v4) endfacet
  edgeproperty epSmooth sharpness 0.0 endedgeproperty
  edgeproperty epSemiSharp sharpness 2.0 endedgeproperty
  edgeproperty epSharp sharpness SLF_INFINITY endedgeproperty
  edge e1 (v1 v2) edgeproperty epSmooth endedge
  edge e2 (v1 v3) edgeproperty epSemiSharp endedge
  edge e3 (v1 v4) edgeproperty epSharp endedge
endmesh
)");
  fx.frame();
  EXPECT_FALSE(fx.diags.has_errors()) << fx.diags.format_all();
  auto* m = dynamic_cast<scene::MeshNode*>(fx.scene->find_geometry("mTetra"));
  ASSERT_NE(m, nullptr);
  const scene::NodeStats& s = m->stats();
  EXPECT_EQ(s.vertices, 4u);
  EXPECT_EQ(s.edges, 6u);
  EXPECT_EQ(s.facets, 4u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.genus, 0);
  const auto& sharp = m->output().facets.edge_tags;
  ASSERT_EQ(sharp.size(), 2u);  // e1 is tagged smooth (0): not a sharp edge
  std::map<std::pair<uint32_t, uint32_t>, float> by;
  for (auto e : sharp) by[{std::min(e.v0, e.v1), std::max(e.v0, e.v1)}] = e.sharpness;
  EXPECT_FLOAT_EQ(by.at({0, 2}), 2.0f);
  EXPECT_FLOAT_EQ(by.at({0, 3}), 1e30f);
  ASSERT_EQ(m->mesh()->vertex_corner.size(), 4u);
  EXPECT_EQ(m->mesh()->vertex_corner[0], 1);
  EXPECT_EQ(m->mesh()->vertex_corner[1] + m->mesh()->vertex_corner[2] + m->mesh()->vertex_corner[3], 0);
}

TEST(SceneBuild, MeshEdgeThatIsNotAnEdgeIsADiagnostic) {
  SceneFixture fx;
  fx.load(R"(
mesh m
  vertex a (0 0 0) endvertex  vertex b (1 0 0) endvertex
  vertex c (1 1 0) endvertex  vertex d (0 1 0) endvertex
  facet q (a b c d) endfacet
  edgeproperty s sharpness 1 endedgeproperty
  edge diag (a c) edgeproperty s endedge
endmesh
)");
  fx.frame();
  EXPECT_TRUE(fx.has_error_containing("edge diag (a c) is not an edge of the mesh"));
  auto* m = fx.scene->find_geometry("m");
  EXPECT_EQ(m->stats().boundary_edges, 4u);
}

TEST(SceneBuild, DeletingAnObjectDeletesItsInstances) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + R"(
object o (f) endobject
object keep (f) endobject
group g instance o id i1 endinstance instance keep endinstance instance o id i2 endinstance endgroup
)");
  fx.frame();
  std::string err;
  ASSERT_TRUE(fx.scene->remove("object", "o", &err)) << err;
  scene::Frame f = fx.frame();
  const auto& items = f.windows.at(0).views.at(0).items;
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].node_id, "keep");
  EXPECT_FALSE(fx.scene->remove("object", "o", &err));
  EXPECT_NE(err.find("no object named 'o'"), std::string::npos);
}

TEST(SceneBuild, InstanceCycleIsReportedNotACrash) {
  SceneFixture fx;
  fx.load(R"(
group a instance b endinstance endgroup
group b instance a endinstance endgroup
)");
  scene::Frame f = fx.frame();
  EXPECT_EQ(f.windows.size(), 1u);
}

// A node instancing itself, directly or through other nodes, is reported once and cut:
// a container then keeps its own input (it used to take its previous result in too and
// grow every frame), and a group instancing itself twice is drawn and merged once (the
// walks used to recurse 64 levels deep, 2^64 times: a hang).
TEST(SceneBuild, CyclesAreCutWhereTheyCloseAndReportedOnce) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + R"(
object o (f) endobject
subdivision s subdivisions 1 instance o endinstance instance s endinstance endsubdivision
group g instance g endinstance instance g endinstance instance o endinstance endgroup
subdivision t subdivisions 0 instance g endinstance endsubdivision
offset q instance r endinstance endoffset
dual r instance q endinstance instance o endinstance enddual
)");
  for (int i = 0; i < 4; ++i) {
    scene::Frame f = fx.frame();
    const auto& s = fx.scene->find_geometry("s")->stats();
    EXPECT_EQ(s.facets, 3u) << "frame " << i;  // o's triangle, refined once; not s itself
    EXPECT_EQ(s.topology_builds, 1u);
    EXPECT_EQ(fx.scene->find_geometry("t")->stats().facets, 1u);  // g's o, once
    size_t drawn_o = 0;
    for (const auto& it : f.windows.at(0).views.at(0).items) drawn_o += it.node_id == "o";
    EXPECT_EQ(drawn_o, 0u);  // o is instanced, so no root; g is instanced by t
  }
  size_t reports = 0;
  for (const Diagnostic& d : fx.diags.all())
    if (d.message.find("instances itself") != std::string::npos) ++reports;
  EXPECT_EQ(reports, 3u) << fx.diags.format_all();  // s, g, and one of q / r
  EXPECT_TRUE(fx.has_error_containing("subdivision s: instances itself"));
  EXPECT_TRUE(fx.has_error_containing("group g: instances itself"));
}

TEST(SceneBuild, AGroupInstancingItselfTwiceIsDrawnOnce) {
  SceneFixture fx;
  fx.load(std::string(kTriangle) + R"(
object o (f) endobject
group g instance g endinstance instance g endinstance instance o endinstance endgroup
group gWorld instance g endinstance endgroup
)");
  scene::Frame f = fx.frame();
  size_t drawn_o = 0;
  for (const auto& it : f.windows.at(0).views.at(0).items) drawn_o += it.node_id == "o";
  EXPECT_EQ(drawn_o, 1u);
}

// Instances nested deeper than kMaxInstanceDepth are cut, with one error: every walk over
// them recurses, and 20000 nested groups overflowed the stack.
TEST(SceneBuild, InstanceChainsDeeperThanTheLimitAreCutOnce) {
  constexpr int kLevels = 20000;
  std::string text = std::string(kTriangle) + "object o (f) endobject\n";
  for (int i = 0; i < kLevels; ++i)
    text += "group g" + std::to_string(i) + " instance g" + std::to_string(i + 1) + " endinstance endgroup\n";
  text += "group g" + std::to_string(kLevels) + " instance o endinstance endgroup\n";
  text += "subdivision s instance g0 endinstance endsubdivision\n";
  text += "group shallow instance g" + std::to_string(kLevels - 10) + " endinstance endgroup\n";
  text += "subdivision t instance shallow endinstance endsubdivision\n";
  SceneFixture fx;
  fx.load(text);
  fx.frame();
  fx.frame();
  size_t reports = 0;
  for (const Diagnostic& d : fx.diags.all())
    if (d.message.find("levels deep") != std::string::npos) ++reports;
  EXPECT_EQ(reports, 1u);
  EXPECT_EQ(fx.scene->find_geometry("s")->stats().facets, 0u);  // o is 20001 levels down
  EXPECT_EQ(fx.scene->find_geometry("t")->stats().facets, 1u);  // 12 levels: within the limit
}
