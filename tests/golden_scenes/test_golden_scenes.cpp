// Every example scene, in the configurations the docs show, rendered by the real
// program and compared with a golden image (tolerance: golden_compare.h, a channel
// off by <= 8 on >= 99.5% of the pixels). Pixel facts that a wrong picture would break
// are asserted too (red boundary highlight present, yellow control mesh present,
// something drawn at all), so regenerating the goldens blindly cannot hide a bug.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>

#include "golden_compare.h"

namespace {

struct Case {
  const char* name;
  const char* scene;
  const char* args;
  bool expect_red = false;     // boundary highlight
  bool expect_yellow = false;  // control mesh
  bool axes = false;           // red, green and blue axis lines (no boundary check then)
};

const Case kCases[] = {
    {"tetrahedron", "tetrahedron.slf", ""},
    {"demo", "demo.slf", "", false, true},
    {"octahedron", "octahedron.slf", ""},
    {"cube_merged", "container-cube.slf", "", false, true},
    {"cube_open_boundary", "container-cube.slf", "--set open=1", true, true},
    // The same with the highlight switched off from the command line: no red.
    {"cube_open_boundary_off", "container-cube.slf", "--set open=1 --boundary off", false, true},
    {"dual_octahedron", "dual-octahedron.slf", "--set oDual(drawcontrols)=1", false, true},
    {"mirror_octahedron", "mirror-octahedron.slf", "--set oMirror(shading)=1"},
    {"subdiv_loop_1", "subdivision-octahedron.slf", "--set oSubdivision(type)=3 --set oSubdivision(subdivisions)=1", false, true},
    {"subdiv_loop_3", "subdivision-octahedron.slf", "--set oSubdivision(type)=3 --set oSubdivision(subdivisions)=3", false, true},
    // Interpolating: the surface passes through the control vertices and hides the cage.
    {"subdiv_zorin_1", "subdivision-octahedron.slf", "--set oSubdivision(type)=2 --set oSubdivision(subdivisions)=1"},
    {"subdiv_zorin_3", "subdivision-octahedron.slf", "--set oSubdivision(type)=2 --set oSubdivision(subdivisions)=3"},
    {"subdiv_doosabin_1", "subdivision-octahedron.slf", "--set oSubdivision(type)=4 --set oSubdivision(subdivisions)=1", false, true},
    {"subdiv_doosabin_3", "subdivision-octahedron.slf", "--set oSubdivision(type)=4 --set oSubdivision(subdivisions)=3", false, true},
    {"subdiv_cc_1", "subdivision-octahedron.slf", "--set oSubdivision(type)=5 --set oSubdivision(subdivisions)=1", false, true},
    {"subdiv_cc_3", "subdivision-octahedron.slf", "--set oSubdivision(type)=5 --set oSubdivision(subdivisions)=3", false, true},
    {"subdiv_creased", "subdivision-creased.slf", "--size 700x200", false, true},
    {"crease_shading", "subdivision-crease-shading.slf", ""},  // split normals along the crease
    {"crease_shading_semi", "subdivision-crease-shading.slf", "--set sharp=2"},  // faded: no split
    {"pebble", "subdivision-pebble.slf", ""},
    {"hull_cloud", "convexhull-cloud.slf", ""},
    {"terrain_delaunay", "terrain-random.slf", "--set oTerrain(drawvertices)=1"},
    {"terrain_voronoi", "terrain-random.slf", "--set oTerrain(voronoi)=1 --set oTerrain(drawdelaunay)=0 --set oTerrain(drawvertices)=1"},
    {"terrain_duality", "terrain-random.slf", "--set oTerrain(voronoi)=1 --set oTerrain(shading)=1"},
    {"terrain_cones", "terrain-random.slf", "--set oTerrain(voronoi)=4 --set oTerrain(drawdelaunay)=0"},
    {"terrain_100_solid", "terrain-random.slf", "--set iPoints=100"},
    {"terrain_100_wire", "terrain-random.slf", "--set iPoints=100 --set oTerrain(shading)=1"},
    {"annulus_input", "annulus.slf", "--set oGeneralFace(drawCDT)=0 --set oGeneralFace(drawcontours)=1 --set oGeneralFace(drawvertices)=1"},
    {"annulus_cdt", "annulus.slf", "--set oGeneralFace(shading)=1 --set oGeneralFace(drawcontours)=1"},
    {"annulus_voronoi", "annulus.slf", "--set oGeneralFace(voronoi)=1 --set oGeneralFace(drawCDT)=0 --set oGeneralFace(drawcontours)=1"},
    {"annulus_offsets", "annulus.slf", "--set oGeneralFace(offsets)=4 --set oGeneralFace(offsetmin)=0.1 --set oGeneralFace(offsetmax)=0.4 --set oGeneralFace(drawoffset)=1 --set oGeneralFace(drawCDT)=0 --set oGeneralFace(drawcontours)=1"},
    {"letter_b", "generalface-letter.slf", ""},
    {"offset_animation_t4", "generalface-offset-animation.slf", "--frames 40 --dt 0.1"},
    {"offset_angular", "offset-octahedron.slf", "--set oOffset(type)=0 --set oOffset(height)=0.3"},
    {"offset_rounded", "offset-octahedron.slf", "--set oOffset(type)=1 --set oOffset(height)=0.3"},
    {"offset_perforated", "offset-octahedron.slf", "--set oOffset(type)=2 --set oOffset(height)=0.15 --set oOffset(width)=0.12"},
    {"offset_ribbon", "offset-ribbon.slf", ""},
    // One of each parametric primitive (closed ones closed: no red).
    {"primitives", "primitives.slf", ""},
    {"sweep_tube", "sweep-tube.slf", ""},  // a capped tube along a polyline, a twisted star loop
    {"sweep_bspline", "sweep-bspline.slf", ""},  // a capped tube along a B-spline, swelling with its controls' scale
    {"curves_axes", "curves-axes.slf", "", false, true, true},
    // Maps on an object's points, a mesh's vertices, a sphere's and a tiled cylinder's
    // domains, and an environment map.
    {"textured", "textured.slf", ""},
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name << " (" << c.scene << " " << c.args << ")"; }

int count_pixels(const slv::render::Image& img, bool (*pred)(const uint8_t*)) {
  int n = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) n += pred(&img.rgba[i]) ? 1 : 0;
  return n;
}

class GoldenScene : public ::testing::TestWithParam<Case> {};

TEST_P(GoldenScene, MatchesGolden) {
  const Case& c = GetParam();
  std::filesystem::create_directories(SLV_GOLDEN_OUT);
  std::string out = std::string(SLV_GOLDEN_OUT) + "/" + c.name + ".png";
  std::filesystem::remove(out);
  // No X: Tk's stand-ins, and the picture cannot depend on a window manager.
  std::string args;
  for (size_t b = 0, e; b < std::string(c.args).size(); b = e + 1) {  // quote each word: oSub(type)=3
    std::string a = c.args;
    e = a.find(' ', b);
    if (e == std::string::npos) e = a.size();
    if (e > b) args += " '" + a.substr(b, e - b) + "'";
  }
  std::string cmd = std::string("env -u DISPLAY '") + SLV_SLIDEVIEW + "' --headless --size 400x300" + args +
                    " -o '" + out + "' '" + SLV_SCENES_DIR + "/" + c.scene + "' 2> '" + out + ".log'";
  int rc = std::system(cmd.c_str());
  ASSERT_EQ(rc, 0) << cmd << " (see " << out << ".log)";
  slv::render::Image img;
  std::string err;
  ASSERT_TRUE(slv::render::read_png(out, &img, &err)) << err;
  int w = c.args && std::string(c.args).find("--size 700x200") != std::string::npos ? 700 : 400;
  EXPECT_EQ(img.width, w);
  // Something other than the background was drawn.
  uint8_t bg[4] = {img.rgba[0], img.rgba[1], img.rgba[2], img.rgba[3]};
  int drawn = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4)
    drawn += (std::abs(img.rgba[i] - bg[0]) + std::abs(img.rgba[i + 1] - bg[1]) + std::abs(img.rgba[i + 2] - bg[2])) > 30;
  EXPECT_GT(drawn, 500) << c.name << ": almost nothing drawn";
  int red = count_pixels(img, [](const uint8_t* p) { return p[0] > 200 && p[1] < 70 && p[2] < 70; });
  int yellow = count_pixels(img, [](const uint8_t* p) { return p[0] > 200 && p[1] > 180 && p[2] < 90; });
  if (c.axes) {
    // Curves in their surface colours: pure red, green and blue lines.
    int green = count_pixels(img, [](const uint8_t* p) { return p[1] > 200 && p[0] < 70 && p[2] < 70; });
    int blue = count_pixels(img, [](const uint8_t* p) { return p[2] > 200 && p[0] < 70 && p[1] < 70; });
    EXPECT_GT(red, 50) << c.name << ": the red x axis is missing";
    EXPECT_GT(green, 50) << c.name << ": the green y axis is missing";
    EXPECT_GT(blue, 50) << c.name << ": the blue z axis is missing";
  } else if (c.expect_red) {
    EXPECT_GT(red, 150) << c.name << ": the boundary highlight is missing";
  } else {
    EXPECT_LT(red, 20) << c.name << ": red boundary pixels where the mesh is closed";
  }
  if (c.expect_yellow) EXPECT_GT(yellow, 100) << c.name << ": the control mesh is missing";
  slv::golden::GoldenCheck g =
      slv::golden::check_golden(img, std::string(SLV_GOLDEN_DIR) + "/" + c.name + ".png", SLV_GOLDEN_OUT);
  EXPECT_TRUE(g.ok) << g.message;
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenScene, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
