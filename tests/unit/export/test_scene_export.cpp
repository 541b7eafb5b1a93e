// The scene exporters (core/export) on a hand-made frame: a tetrahedron drawn three
// times (as it is, moved by +10 in x with another surface, mirrored to x = -10),
// under an ambient and a directional light, in a 200x100 window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "export/export_view.h"
#include "export/gltf.h"
#include "export/obj_scene.h"
#include "export/pov.h"
#include "export/scene_export.h"
#include "export/stl_scene.h"

namespace slv::exporter {
namespace {

struct Fixture {
  draw::MeshBuffers tet;
  scene::Frame frame;

  Fixture() {
    // Counter-clockwise seen from outside, centred on the origin.
    tet.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    for (const glm::vec3& p : tet.positions) tet.normals.push_back(glm::normalize(p));
    tet.triangles = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    scene::Material clay;
    clay.color = {0.8f, 0.5f, 0.25f};
    clay.ka = 0.3f, clay.kd = 0.5f, clay.ks = 0.4f, clay.exponent = 30.0f;
    scene::Material blue;
    blue.color = {0.2f, 0.3f, 0.9f};

    scene::WindowFrame w;
    w.id = "wTest";
    w.background = {0.1f, 0.2f, 0.3f};
    w.width_hint = 200;
    w.height_hint = 100;
    scene::View v;
    v.view = glm::lookAt(glm::vec3(0, 0, 30), glm::vec3(0), glm::vec3(0, 1, 0));
    v.eye = {0, 0, 30};
    v.left = v.bottom = -0.5f;
    v.right = v.top = 0.5f;
    v.znear = 1.0f;
    v.zfar = 100.0f;
    scene::Light amb;
    amb.type = scene::LightType::Ambient;
    amb.color = glm::vec3(0.2f);
    scene::Light key;
    key.type = scene::LightType::Directional;
    key.color = glm::vec3(0.8f);
    key.direction = {0, 0, -1};
    v.lights = {amb, key};
    scene::DrawItem a;
    a.mesh = &tet;
    a.material = clay;
    a.shading = scene::Shading::Phong;
    a.node_id = "tet";
    scene::DrawItem b = a;
    b.model = glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0));
    b.material = blue;
    b.shading = scene::Shading::Flat;
    scene::DrawItem c = a;
    c.model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(-10, 0, 0)), glm::vec3(-1, 1, 1));
    v.items = {a, b, c};
    w.views.push_back(v);
    frame.windows.push_back(w);
  }

  ExportView view() {
    ExportView e;
    std::string error;
    EXPECT_TRUE(pick_view(frame, 0, 0, &e, &error)) << error;
    return e;
  }
};

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

uint32_t u32_at(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}
float f32_at(const std::string& s, size_t at) {
  float v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

TEST(ExportView, TakesTheFirstViewWithItsWindowFittedToThePicture) {
  Fixture f;
  const ExportView e = f.view();
  EXPECT_EQ(e.width, 200);
  EXPECT_EQ(e.height, 100);
  ASSERT_EQ(e.items.size(), 3u);
  EXPECT_EQ(e.items[0].name, "tet");
  EXPECT_EQ(e.items[1].name, "tet.2");
  EXPECT_EQ(e.items[2].name, "tet.3");
  EXPECT_EQ(e.materials.size(), 2u);  // clay (twice) and blue
  EXPECT_EQ(e.triangle_count(), 12u);
  EXPECT_EQ(e.vertex_count(), 12u);
  // keep_ratio widens x to the 2:1 picture, as the renderer does.
  EXPECT_DOUBLE_EQ(e.camera.left, -1.0);
  EXPECT_DOUBLE_EQ(e.camera.right, 1.0);
  EXPECT_DOUBLE_EQ(e.camera.top, 0.5);
  EXPECT_NEAR(e.camera.eye().z, 30.0, 1e-9);
  EXPECT_NEAR(e.bbox_min.x, -11.0, 1e-6);
  EXPECT_NEAR(e.bbox_max.x, 11.0, 1e-6);
  EXPECT_TRUE(e.items[0].smooth);
  EXPECT_FALSE(e.items[1].smooth);
  EXPECT_TRUE(e.items[2].mirrors());
  // An explicit size wins over the window's.
  ExportView big;
  std::string error;
  ASSERT_TRUE(pick_view(f.frame, 300, 300, &big, &error));
  EXPECT_EQ(big.width, 300);
  EXPECT_DOUBLE_EQ(big.camera.right, 0.5);
}

TEST(ExportView, DropsTrianglesThatIndexNoVertex) {
  Fixture f;
  f.tet.triangles.insert(f.tet.triangles.begin() + 3, {0, 1, 9});  // a second triangle out of range
  const ExportView e = f.view();
  EXPECT_EQ(e.items[0].triangle_count(), 4u);
  EXPECT_EQ(e.items[0].parts.size(), 2u);  // the ranges around the dropped one
}

TEST(ExportView, SplitsItemsBySurfaceBatches) {
  Fixture f;
  scene::Material green;
  green.color = {0, 1, 0};
  f.frame.materials = {green};
  f.tet.batches = {{0, 2, -1}, {2, 2, 0}};  // two triangles of the item's own, two green
  const ExportView e = f.view();
  ASSERT_EQ(e.items[0].parts.size(), 2u);
  EXPECT_NE(e.items[0].parts[0].material, e.items[0].parts[1].material);
  EXPECT_EQ(e.materials.size(), 3u);
  const std::string pov = write_pov(e, "t");
  EXPECT_EQ(count(pov, "texture_list { 2"), 3u);  // every item draws both surfaces
}

TEST(Glb, HeaderChunksAndAccessorsAgree) {
  Fixture f;
  const std::string glb = write_glb(f.view());
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(u32_at(glb, 0), 0x46546C67u);  // "glTF"
  EXPECT_EQ(u32_at(glb, 4), 2u);
  EXPECT_EQ(u32_at(glb, 8), glb.size());
  const uint32_t json_len = u32_at(glb, 12);
  EXPECT_EQ(u32_at(glb, 16), 0x4E4F534Au);  // JSON
  EXPECT_EQ(json_len % 4, 0u);
  const std::string json = glb.substr(20, json_len);
  const size_t bin_at = 20 + json_len;
  const uint32_t bin_len = u32_at(glb, bin_at);
  EXPECT_EQ(u32_at(glb, bin_at + 4), 0x004E4942u);  // BIN
  EXPECT_EQ(bin_len % 4, 0u);
  EXPECT_EQ(bin_at + 8 + bin_len, glb.size());
  EXPECT_NE(json.find("\"buffers\":[{\"byteLength\":" + std::to_string(bin_len) + "}]"), std::string::npos);

  // Views and accessors: every view inside the BIN chunk, 4-byte aligned, as long as
  // its accessor's elements.
  std::regex view_re("\\{\"buffer\":0,\"byteOffset\":(\\d+),\"byteLength\":(\\d+)");
  std::vector<std::pair<size_t, size_t>> views;
  for (std::sregex_iterator i(json.begin(), json.end(), view_re), end; i != end; ++i)
    views.emplace_back(std::stoul((*i)[1]), std::stoul((*i)[2]));
  std::regex acc_re("\\{\"bufferView\":(\\d+),\"componentType\":(\\d+),\"count\":(\\d+),\"type\":\"(\\w+)\"");
  std::vector<size_t> counts;
  for (std::sregex_iterator i(json.begin(), json.end(), acc_re), end; i != end; ++i) {
    const size_t view = std::stoul((*i)[1]), n = std::stoul((*i)[3]);
    const std::string type = (*i)[4];
    const size_t comps = type == "VEC3" ? 3 : type == "VEC2" ? 2 : 1;
    ASSERT_LT(view, views.size());
    EXPECT_EQ(views[view].first % 4, 0u);
    EXPECT_EQ(views[view].second, n * comps * 4) << "accessor over view " << view;
    EXPECT_LE(views[view].first + views[view].second, bin_len);
    counts.push_back(n);
  }
  // Two meshes (the mirrored item shares the first one's): POSITION and NORMAL of 4,
  // 12 indices; then POSITION of 4 and 12 indices (flat: no NORMAL).
  EXPECT_EQ(counts, (std::vector<size_t>{4, 4, 12, 4, 12}));
  EXPECT_EQ(count(json, "\"primitives\""), 2u);
  EXPECT_EQ(count(json, "\"mesh\":0"), 2u);
  EXPECT_EQ(count(json, "\"mesh\":1"), 1u);
  EXPECT_EQ(count(json, "\"POSITION\""), 2u);
  EXPECT_EQ(count(json, "\"NORMAL\""), 1u);
  EXPECT_NE(json.find("\"min\":[-1,-1,-1],\"max\":[1,1,1]"), std::string::npos);
  // The moved item's node carries its translation; the camera its place.
  EXPECT_NE(json.find("\"name\":\"tet.2\",\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,10,0,0,1]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"type\":\"perspective\""), std::string::npos);
  EXPECT_NE(json.find("\"aspectRatio\":2"), std::string::npos);
  EXPECT_NE(json.find("\"baseColorFactor\":[0.8,0.5,0.25,1]"), std::string::npos);
  EXPECT_NE(json.find("\"KHR_lights_punctual\""), std::string::npos);
  // The first index buffer is the tetrahedron's, in the BIN chunk where its view says.
  const size_t idx_view = 2;
  const size_t at = bin_at + 8 + views[idx_view].first;
  EXPECT_EQ(u32_at(glb, at + 4), 1u);
  EXPECT_EQ(u32_at(glb, at + 8), 2u);
}

TEST(Glb, EmbedsATextureMapAsPng) {
  Fixture f;
  auto checker = std::make_shared<io::Image>();
  checker->width = checker->height = 2;
  checker->rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
  f.tet.texcoords = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  for (scene::DrawItem& it : f.frame.windows[0].views[0].items) {
    it.material.texture = checker;
    it.material.texture_mode = scene::TextureMode::Map;
  }
  const std::string glb = write_glb(f.view());
  const std::string json = glb.substr(20, u32_at(glb, 12));
  EXPECT_EQ(count(json, "\"mimeType\":\"image/png\""), 1u);  // one bitmap, shared
  EXPECT_EQ(count(json, "\"baseColorTexture\":{\"index\":0"), 2u);  // clay and blue
  EXPECT_EQ(count(json, "\"baseColorFactor\":[1,1,1,1]"), 2u);
  EXPECT_EQ(count(json, "\"TEXCOORD_0\""), 2u);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(json, m, std::regex("\"images\":\\[\\{\"bufferView\":(\\d+)")));
  std::regex view_re("\\{\"buffer\":0,\"byteOffset\":(\\d+),\"byteLength\":(\\d+)");
  std::vector<size_t> offsets;
  for (std::sregex_iterator i(json.begin(), json.end(), view_re), end; i != end; ++i) offsets.push_back(std::stoul((*i)[1]));
  const size_t at = 20 + json.size() + 8 + offsets.at(std::stoul(m[1]));
  EXPECT_EQ(glb.substr(at, 4), "\x89PNG");
  // v flipped: glTF's (0, 0) is the image's top left, the viewer's its bottom left.
  EXPECT_NE(json.find("\"type\":\"VEC2\""), std::string::npos);
}

TEST(Curves, AreLinesInGlbAndObj) {
  Fixture f;
  draw::LineSet axis;
  axis.points = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 2, 0}};  // two segments
  scene::DrawItem c;
  c.lines = &axis;
  c.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5));
  c.material.color = {1, 1, 0};
  c.unlit = true;
  c.node_id = "cAxis";
  f.frame.windows[0].views[0].items.push_back(c);
  const ExportView e = f.view();
  ASSERT_EQ(e.curves.size(), 1u);
  EXPECT_EQ(e.curves[0].segment_count(), 2u);
  EXPECT_NEAR(e.bbox_max.z, 5.0, 1e-9);
  const std::string glb = write_glb(e);
  const std::string json = glb.substr(20, u32_at(glb, 12));
  EXPECT_EQ(count(json, "\"mode\":1"), 1u);
  EXPECT_NE(json.find("\"count\":4,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,2,0]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"name\":\"cAxis\",\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,5,1]"), std::string::npos);
  EXPECT_NE(json.find("\"extensionsUsed\":[\"KHR_lights_punctual\",\"KHR_materials_unlit\"]"), std::string::npos);
  const ObjText t = write_obj_scene(e, "s.mtl");
  EXPECT_NE(t.obj.find("\no cAxis\nusemtl curve_0\nv 0 0 5\nv 1 0 5\nv 1 0 5\nv 1 2 5\nl 13 14\nl 15 16\n"), std::string::npos)
      << t.obj.substr(t.obj.size() - 200);
  EXPECT_NE(t.mtl.find("newmtl curve_0\nKa 0 0 0\nKd 1 1 0"), std::string::npos);
  // No lines in STL or POV-Ray: the surfaces alone.
  EXPECT_EQ(write_stl_scene(e).size(), 84u + 50u * 12u);
  EXPECT_EQ(count(write_pov(e, "t"), "mesh2 {"), 3u);
}

TEST(ObjScene, WorldCoordinatesMaterialsAndMirroredWinding) {
  Fixture f;
  const ObjText t = write_obj_scene(f.view(), "scene.mtl");
  EXPECT_NE(t.obj.find("mtllib scene.mtl\n"), std::string::npos);
  std::istringstream in(t.obj);
  std::string line, object;
  std::vector<glm::dvec3> v;
  size_t faces = 0, normals = 0;
  std::map<std::string, std::vector<glm::dvec3>> by_object;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "o") ls >> object;
    if (tag == "v") {
      glm::dvec3 p;
      ls >> p.x >> p.y >> p.z;
      v.push_back(p);
      by_object[object].push_back(p);
    }
    if (tag == "vn") ++normals;
    if (tag == "f") {
      ++faces;
      int a, b, c;
      char slash;
      auto corner = [&](int* i) {
        ls >> *i;
        while (ls.peek() == '/') {  // v//vn
          ls >> slash;
          if (ls.peek() == '/') ls >> slash;
          int skip;
          ls >> skip;
        }
      };
      corner(&a), corner(&b), corner(&c);
      ASSERT_TRUE(a >= 1 && b >= 1 && c >= 1 && size_t(std::max({a, b, c})) <= v.size()) << line;
      // Counter-clockwise seen from outside, the mirrored copy too: the normal points
      // away from the copy's centre.
      const glm::dvec3 p = v[a - 1], q = v[b - 1], r = v[c - 1];
      const glm::dvec3 centre(std::round((p.x + q.x + r.x) / 30.0) * 10.0, 0, 0);
      EXPECT_GT(glm::dot(glm::cross(q - p, r - p), (p + q + r) / 3.0 - centre), 0.0) << object << ": " << line;
    }
  }
  EXPECT_EQ(v.size(), 12u);
  EXPECT_EQ(faces, 12u);
  EXPECT_EQ(normals, 8u);  // the two PHONG items; the FLAT one has none
  ASSERT_EQ(by_object["tet.2"].size(), 4u);
  for (const glm::dvec3& p : by_object["tet.2"]) EXPECT_TRUE(p.x >= 9.0 && p.x <= 11.0) << p.x;
  for (const glm::dvec3& p : by_object["tet.3"]) EXPECT_TRUE(p.x >= -11.0 && p.x <= -9.0) << p.x;
  EXPECT_EQ(count(t.obj, "usemtl surface_1"), 1u);
  EXPECT_EQ(count(t.mtl, "newmtl"), 2u);
  EXPECT_NE(t.mtl.find("Kd 0.4 0.25 0.125"), std::string::npos) << t.mtl;  // kd * color
  EXPECT_NE(t.mtl.find("Ns 30"), std::string::npos);
}

TEST(StlScene, TrianglesMovedAndFacingOut) {
  Fixture f;
  const std::string stl = write_stl_scene(f.view());
  ASSERT_EQ(stl.size(), 84u + 50u * 12u);
  EXPECT_EQ(u32_at(stl, 80), 12u);
  for (size_t t = 0; t < 12; ++t) {
    const size_t at = 84 + 50 * t;
    glm::dvec3 n(f32_at(stl, at), f32_at(stl, at + 4), f32_at(stl, at + 8)), c(0.0);
    for (int k = 0; k < 3; ++k)
      c += glm::dvec3(f32_at(stl, at + 12 + 12 * k), f32_at(stl, at + 16 + 12 * k), f32_at(stl, at + 20 + 12 * k)) / 3.0;
    const double centre = t < 4 ? 0.0 : t < 8 ? 10.0 : -10.0;  // items in order
    EXPECT_NEAR(c.x, centre, 1.0) << "triangle " << t;
    EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
    EXPECT_GT(glm::dot(n, c - glm::dvec3(centre, 0, 0)), 0.0) << "triangle " << t << " faces inwards";
  }
}

TEST(Pov, CameraLightsMeshesAndMatrices) {
  Fixture f;
  const std::string pov = write_pov(f.view(), "fixture");
  EXPECT_NE(pov.find("povray +W200 +H100"), std::string::npos);
  EXPECT_NE(pov.find("#version 3.7;"), std::string::npos);
  EXPECT_EQ(count(pov, "mesh2 {"), 3u);
  EXPECT_EQ(count(pov, "vertex_vectors { 4,"), 3u);
  EXPECT_EQ(count(pov, "normal_vectors { 4,"), 2u);  // not for the FLAT item
  EXPECT_EQ(count(pov, "face_indices { 4,"), 3u);
  EXPECT_EQ(count(pov, "#declare slv_surface_"), 2u);
  EXPECT_NE(pov.find("\n  matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 10, 0, 0>"), std::string::npos);
  EXPECT_NE(pov.find("\n  matrix <-1, 0, 0, 0, 1, 0, 0, 0, 1, -10, 0, 0>"), std::string::npos);
  EXPECT_NE(pov.find("location <0, 0, 30>"), std::string::npos);
  EXPECT_NE(pov.find("right <2, 0, 0>"), std::string::npos);  // the fitted 2:1 window
  EXPECT_NE(pov.find("up <0, 1, 0>"), std::string::npos);
  EXPECT_NE(pov.find("direction <0, 0, -1>"), std::string::npos);
  EXPECT_NE(pov.find("ambient_light rgb <0.2, 0.2, 0.2>"), std::string::npos);
  EXPECT_EQ(count(pov, "light_source {"), 1u);
  EXPECT_NE(pov.find("parallel point_at <0, 0, 0>"), std::string::npos);
  EXPECT_NE(pov.find("background { rgb <0.1, 0.2, 0.3> }"), std::string::npos);
  EXPECT_NE(pov.find("finish { ambient 0.3 diffuse 0.5 specular 0.4 roughness 0.033333335"), std::string::npos) << pov;
}

TEST(Pov, ParallelCameraIsOrthographic) {
  Fixture f;
  f.frame.windows[0].views[0].perspective = false;
  f.frame.windows[0].views[0].znear = -5.0f;  // straddles the eye
  const std::string pov = write_pov(f.view(), "fixture");
  EXPECT_NE(pov.find("orthographic\n  location <0, 0, 35>"), std::string::npos) << pov.substr(0, 600);
}

TEST(ExportScene, WritesFilesAndSaysWhatWentWrong) {
  Fixture f;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "slv_scene_export_test";
  std::filesystem::create_directories(dir);
  std::string error;
  SceneExportOptions o;
  ASSERT_TRUE(export_scene(f.frame, (dir / "s.obj").string(), o, &error)) << error;
  EXPECT_TRUE(std::filesystem::exists(dir / "s.mtl"));
  ASSERT_TRUE(export_scene(f.frame, (dir / "s.GLB").string(), o, &error)) << error;
  EXPECT_EQ(scene_format_from_path("x.Pov"), SceneFormat::Pov);

  EXPECT_FALSE(export_scene(f.frame, (dir / "s.dae").string(), o, &error));
  EXPECT_NE(error.find("s.dae"), std::string::npos);
  EXPECT_NE(error.find("expected .pov, .glb, .obj, .stl or .rib"), std::string::npos) << error;

  const std::string unwritable = (dir / "no-such-folder" / "s.pov").string();
  EXPECT_FALSE(export_scene(f.frame, unwritable, o, &error));
  EXPECT_NE(error.find("cannot write '" + unwritable + "'"), std::string::npos) << error;

  scene::Frame empty;
  EXPECT_FALSE(export_scene(empty, (dir / "e.pov").string(), o, &error));
  EXPECT_NE(error.find("no window"), std::string::npos) << error;

  std::string note;
  f.frame.windows[0].views.push_back(f.frame.windows[0].views[0]);
  ASSERT_TRUE(export_scene(f.frame, (dir / "two.stl").string(), o, &error, &note)) << error;
  EXPECT_NE(note.find("2 views"), std::string::npos) << note;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace slv::exporter
