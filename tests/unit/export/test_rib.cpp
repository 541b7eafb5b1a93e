// RIB export (export/rib.h) read back by an independent RIB checker
// (rib_check.h): the syntax, the blocks, the array lengths, and what the scene put where.
#include <gtest/gtest.h>

#include <sstream>

#include "rib_check.h"
#include "export/rib.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::RibCheck;
using slv::test::SceneFixture;

namespace {

const char* kScene = R"(
surface sGold color (0.9 0.7 0.2) reflectivity (0.2 0.7 0.5) exponent 20 endsurface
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
  edgeproperty epSemiSharp sharpness 2.0 endedgeproperty
  edgeproperty epSharp sharpness SLF_INFINITY endedgeproperty
  edge e2 (v1 v3) edgeproperty epSemiSharp endedge
  edge e3 (v1 v4) edgeproperty epSharp endedge
endmesh
subdivision sCC
  type SLF_SUBDIVISION_CATMULL_CLARK
  subdivisions 2
  surface sGold
  ribbegin "Attribute \"displacementbound\" \"sphere\" [0.1]"
  ribend "# end of sCC"
  instance mTetra endinstance
endsubdivision
subdivision sLoop type SLF_SUBDIVISION_TRIANGLE_LOOP subdivisions 1 instance mTetra endinstance endsubdivision
subdivision sDoo type SLF_SUBDIVISION_DOO_SABIN subdivisions 1 instance mTetra endinstance endsubdivision
group gWorld
  instance sCC id iLeft translate (-3 0 0) endinstance
  instance sLoop id iMid endinstance
  instance sDoo id iRight translate (3 0 0) endinstance
endgroup
window w background (0.1 0.2 0.3) endwindow
viewport vp w endviewport
camera cam projection SLF_PERSPECTIVE frustum (-0.3 -0.2 -30) (0.3 0.2 -0.5) endcamera
group gCam instance cam id iCam lookat eye (0 2 12) target (0 0 0) up (0 1 0) endlookat endinstance endgroup
light lAmb type SLF_AMBIENT color (0.2 0.2 0.2) endlight
light lKey type SLF_DIRECTIONAL color (0.8 0.8 0.8) endlight
render vp gCam.iCam.cam gWorld light lAmb light lKey endrender
)";

std::string export_rib(SceneFixture& fx) {
  scene::Frame f = fx.frame();
  std::ostringstream out;
  std::string err;
  EXPECT_TRUE(exporter::write_rib(*fx.scene, f, {}, out, &err)) << err;
  return out.str();
}

}  // namespace

TEST(RibExport, IsValidRibWithTheScenesHierarchyAndTags) {
  SceneFixture fx;
  fx.load(kScene);
  ASSERT_FALSE(fx.diags.has_errors()) << fx.diags.format_all();
  const std::string rib = export_rib(fx);
  RibCheck c(rib);
  for (const std::string& p : c.problems) ADD_FAILURE() << p;
  EXPECT_EQ(c.counts["WorldBegin"], 1);
  EXPECT_EQ(c.counts["LightSource"], 2);
  // Catmull-Clark and Loop go to the renderer as their control mesh; Doo-Sabin (not
  // a RenderMan scheme) as its refined polygons.
  EXPECT_EQ(c.counts["SubdivisionMesh"], 2);
  EXPECT_EQ(c.counts["PointsPolygons"], 1);
  // Two sharp edges and one corner vertex, in each of the two subdivision meshes.
  EXPECT_EQ(c.counts["tag:crease"], 4);
  EXPECT_EQ(c.counts["tag:corner"], 2);
  EXPECT_NE(rib.find("SubdivisionMesh \"catmull-clark\" [3 3 3 3]"), std::string::npos) << rib;
  EXPECT_NE(rib.find("SubdivisionMesh \"loop\""), std::string::npos);
  EXPECT_NE(rib.find("[\"crease\" \"crease\" \"corner\""), std::string::npos) << rib;
  // The infinite crease is written as SLF_INFINITY's sharpness (10 and above: infinitely sharp).
  EXPECT_NE(rib.find("] [2 10 10] \"P\""), std::string::npos) << rib;
  // ribbegin/ribend inside sCC's own block, around its geometry and after its surface.
  const size_t open = rib.find("AttributeBegin  # subdivision sCC");
  const size_t begin = rib.find("Attribute \"displacementbound\" \"sphere\" [0.1]");
  const size_t surf = rib.find("Surface \"plastic\" \"Ka\" [0.2] \"Kd\" [0.7] \"Ks\" [0.5] \"roughness\" [0.05]");
  const size_t mesh = rib.find("SubdivisionMesh \"catmull-clark\"");
  const size_t end = rib.find("# end of sCC");
  ASSERT_NE(open, std::string::npos);
  EXPECT_LT(open, begin);
  EXPECT_LT(begin, surf);
  EXPECT_LT(surf, mesh);
  EXPECT_LT(mesh, end);
  // The instance's translation, as a row-vector matrix (the translation last).
  EXPECT_NE(rib.find("ConcatTransform [1 0 0 0 0 1 0 0 0 0 1 0 -3 0 0 1]"), std::string::npos) << rib;
  EXPECT_NE(rib.find("Imager \"background\" \"bgcolor\" [0.1 0.2 0.3]"), std::string::npos);
}

TEST(RibExport, TheCameraIsTheViewersFrustum) {
  SceneFixture fx;
  fx.load(kScene);
  const std::string rib = export_rib(fx);
  // The frustum is x +-0.3, y +-0.2 at distance 1 (aspect 1.5); the picture 800x600
  // (4:3): the viewer keeps the ratio by widening y to +-0.225, and at fov 90 the
  // screen window is that rectangle.
  EXPECT_NE(rib.find("ScreenWindow -0.3 0.3 -0.225 0.225"), std::string::npos) << rib;
  EXPECT_NE(rib.find("Projection \"perspective\" \"fov\" [90]"), std::string::npos);
  EXPECT_NE(rib.find("Clipping 0.5 30"), std::string::npos) << rib;
  EXPECT_NE(rib.find("Format 800 600 1"), std::string::npos) << rib;
  EXPECT_NE(rib.find("Scale 1 1 -1"), std::string::npos);
}

TEST(RibExport, TheCheckerCatchesBrokenRib) {
  // The checker must fail what a broken writer would write.
  EXPECT_FALSE(RibCheck("WorldBegin\nAttributeBegin\nWorldEnd\n").ok());
  EXPECT_FALSE(RibCheck("PointsPolygons [3 3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0]\n").ok());
  EXPECT_FALSE(RibCheck("PointsPolygons [3] [0 1 2] \"P\" [0 0 0 1 0 0]\n").ok());
  EXPECT_FALSE(RibCheck("SubdivisionMesh \"catmull-clark\" [3] [0 1 2] [\"crease\"] [2] [0 1] [2] \"P\" [0 0 0 1 0 0 0 1 0]\n").ok());
  EXPECT_FALSE(RibCheck("Frobnicate 1 2\n").ok());
  EXPECT_TRUE(RibCheck("SubdivisionMesh \"catmull-clark\" [3] [0 1 2] [\"crease\"] [2 1] [0 1] [2] \"P\" [0 0 0 1 0 0 0 1 0]\n").ok());
}
