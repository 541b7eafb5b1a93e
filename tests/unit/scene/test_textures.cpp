// Textures as a scene builds them: a surface's bitmap read (beside the scene file)
// into its material, or one located warning and no texture; texture coordinates from
// points (objects) and vertices (meshes) into the draw buffers; a primitive's
// `texture` field mapping its domain; a changed texture coordinate rebuilding.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fake_engine.h"
#include "scene_fixture.h"
#include "scene/nodes/surface.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {

// A 2x1 PPM (red, blue) in a temporary folder; returns its path.
std::string write_ppm(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "slv_textures";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream f(path, std::ios::binary);
  f << "P6\n2 1\n255\n";
  const unsigned char px[] = {255, 0, 0, 0, 0, 255};
  f.write(reinterpret_cast<const char*>(px), sizeof px);
  return path;
}

const scene::MeshBuffers& buffers(SceneFixture& fx, const std::string& id) {
  return fx.scene->find_geometry(id)->output().buffers;
}

}  // namespace

TEST(Textures, BitmapIsReadIntoTheMaterial) {
  const std::string path = write_ppm("two.ppm");
  SceneFixture fx;
  fx.load("surface s bitmap \"" + path + "\" SLF_TEXMAP endsurface\n"
          "surface e bitmap \"" + path + "\" SLF_ENVMAP endsurface\n");
  scene::Frame f = fx.frame();
  EXPECT_EQ(fx.diags.warning_count(), 0u) << fx.diags.format_all();
  ASSERT_EQ(f.materials.size(), 2u);
  ASSERT_TRUE(f.materials[0].texture);
  EXPECT_EQ(f.materials[0].texture_mode, scene::TextureMode::Map);
  EXPECT_EQ(f.materials[1].texture_mode, scene::TextureMode::Environment);
  EXPECT_EQ(f.materials[0].texture->width, 2);
  EXPECT_EQ(f.materials[0].texture->rgba[0], 255);
  EXPECT_EQ(f.materials[0].texture->rgba[6], 255);  // the second pixel's blue
  // One file, one copy of its pixels.
  EXPECT_EQ(f.materials[0].texture.get(), f.materials[1].texture.get());
}

TEST(Textures, MissingBitmapIsOneLocatedWarningAndNoTexture) {
  SceneFixture fx;
  fx.load("surface s color (1 0 0)\n  bitmap \"no_such_texture.gif\" SLF_TEXMAP\nendsurface\n");
  scene::Frame f = fx.frame();
  fx.frame();
  const std::vector<std::string> w = fx.located(Severity::Warning, "no_such_texture.gif");
  ASSERT_EQ(w.size(), 1u) << fx.diags.format_all();
  EXPECT_EQ(w[0].rfind("2:3 ", 0), 0u) << w[0];
  EXPECT_NE(w[0].find("cannot open"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("drawn in its colour"), std::string::npos) << w[0];
  EXPECT_FALSE(f.materials[0].texture);
  EXPECT_EQ(f.materials[0].texture_mode, scene::TextureMode::None);
}

TEST(Textures, UnknownModeWarnsAndMaps) {
  const std::string path = write_ppm("mode.ppm");
  SceneFixture fx;
  fx.load("surface s bitmap \"" + path + "\" 7 endsurface\n");
  scene::Frame f = fx.frame();
  EXPECT_EQ(fx.located(Severity::Warning, "is not SLF_TEXMAP").size(), 1u) << fx.diags.format_all();
  EXPECT_EQ(f.materials[0].texture_mode, scene::TextureMode::Map);
}

TEST(Textures, ObjectTakesItsPointsCoordinates) {
  SceneFixture fx;
  fx.load(R"(
point a (0 0 0) texture (0 0) endpoint
point b (1 0 0) texture (1 0) endpoint
point c (1 1 0) texture (1 1 0.5) endpoint
point d (0 1 0) endpoint
face f (a b c d) endface
object o (f) endobject
)");
  fx.frame();
  const scene::MeshBuffers& b = buffers(fx, "o");
  ASSERT_EQ(b.texcoords.size(), b.positions.size());
  for (size_t i = 0; i < b.positions.size(); ++i) {
    // Each point's own coordinate (d has none: 0 0).
    const glm::vec3 p = b.positions[i];
    const glm::vec2 want = p == glm::vec3(0, 1, 0) ? glm::vec2(0, 0) : glm::vec2(p.x, p.y);
    EXPECT_EQ(b.texcoords[i], want) << "vertex at " << p.x << " " << p.y;
  }
}

TEST(Textures, ObjectWithoutCoordinatesHasNone) {
  SceneFixture fx;
  fx.load("point a (0 0 0) endpoint point b (1 0 0) endpoint point c (0 1 0) endpoint\n"
          "face f (a b c) endface object o (f) endobject\n");
  fx.frame();
  EXPECT_TRUE(buffers(fx, "o").texcoords.empty());
}

TEST(Textures, MeshTakesItsVerticesCoordinates) {
  SceneFixture fx;
  fx.load(R"(
mesh m
  vertex a (0 0 0) texture (0.25 0.5) endvertex
  vertex b (1 0 0) texture (0.75 0.5) endvertex
  vertex c (0 1 0) texture (0.25 1) endvertex
  facet f (a b c) endfacet
endmesh
)");
  fx.frame();
  const scene::MeshBuffers& b = buffers(fx, "m");
  ASSERT_EQ(b.texcoords.size(), b.positions.size());
  for (size_t i = 0; i < b.positions.size(); ++i)
    EXPECT_EQ(b.texcoords[i], glm::vec2(0.25f + 0.5f * b.positions[i].x, 0.5f + 0.5f * b.positions[i].y));
}

TEST(Textures, PrimitiveTextureFieldMapsItsDomain) {
  SceneFixture fx;
  fx.load("disk d thetaslices 8 texture (2 3) (4 7) enddisk\n");
  fx.frame();
  const scene::MeshBuffers& b = buffers(fx, "d");
  ASSERT_EQ(b.texcoords.size(), b.positions.size());
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (const glm::vec2& t : b.texcoords) {
    lo = glm::min(lo, t);
    hi = glm::max(hi, t);
  }
  EXPECT_EQ(lo, glm::vec2(2, 3));
  EXPECT_EQ(hi, glm::vec2(4, 7));
}

TEST(Textures, OneTextureCoordinateIsWarnedAboutOnce) {
  SceneFixture fx;
  fx.load("sphere s texture (0 0) endsphere\n");
  fx.frame();
  fx.frame();
  EXPECT_EQ(fx.located(Severity::Warning, "expected 2 (A C) or 4 (A B C D)").size(), 1u) << fx.diags.format_all();
}

TEST(Textures, ADynamicCoordinateRebuilds) {
  SceneFixture fx;
  fx.load("point a (0 0 0) texture ({u} 0) endpoint point b (1 0 0) endpoint point c (0 1 0) endpoint\n"
          "face f (a b c) endface object o (f) endobject\n");
  FakeEngine eng;
  eng.vars["u"] = "0.5";
  fx.frame(&eng);
  EXPECT_EQ(buffers(fx, "o").texcoords[0].x, 0.5f);
  eng.vars["u"] = "0.75";
  fx.frame(&eng);
  EXPECT_EQ(buffers(fx, "o").texcoords[0].x, 0.75f);
  EXPECT_EQ(fx.scene->find_geometry("o")->stats().topology_builds, 2u);
}
