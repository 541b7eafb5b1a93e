// The non-GL parts: PNG round trips and bad files, the comparison's arithmetic, and
// the embedded shader table.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "golden_compare.h"
#include "slv_shaders/shaders.h"

namespace slv::golden {
namespace {

namespace fs = std::filesystem;

render::Image gradient(int w, int h) {
  render::Image img{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * h * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &img.rgba[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = static_cast<uint8_t>(x * 7);
      p[1] = static_cast<uint8_t>(y * 13);
      p[2] = static_cast<uint8_t>(x ^ y);
      p[3] = static_cast<uint8_t>(255 - x);
    }
  return img;
}

fs::path tmp(const std::string& name) { return fs::path(SLV_GOLDEN_OUT) / name; }

TEST(PngIo, RoundTripIsExact) {
  fs::create_directories(SLV_GOLDEN_OUT);
  render::Image a = gradient(37, 21);  // odd sizes: no row-alignment assumptions
  std::string err;
  ASSERT_TRUE(render::write_png(tmp("roundtrip.png").string(), a, &err)) << err;
  render::Image b;
  ASSERT_TRUE(render::read_png(tmp("roundtrip.png").string(), &b, &err)) << err;
  EXPECT_EQ(b.width, 37);
  EXPECT_EQ(b.height, 21);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(PngIo, BadFilesGiveErrors) {
  fs::create_directories(SLV_GOLDEN_OUT);
  render::Image img;
  std::string err;
  EXPECT_FALSE(render::read_png(tmp("does-not-exist.png").string(), &img, &err));
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
  { std::ofstream(tmp("text.png")) << "this is not a png at all"; }
  EXPECT_FALSE(render::read_png(tmp("text.png").string(), &img, &err));
  EXPECT_NE(err.find("not a PNG"), std::string::npos) << err;
  // A valid signature followed by garbage: libpng's error comes back, no crash.
  {
    std::ofstream f(tmp("truncated.png"), std::ios::binary);
    const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    f.write(reinterpret_cast<const char*>(sig), 8);
    f << "garbage garbage garbage garbage";
  }
  EXPECT_FALSE(render::read_png(tmp("truncated.png").string(), &img, &err));
  EXPECT_FALSE(err.empty());
  render::Image wrong{4, 4, std::vector<uint8_t>(10)};
  EXPECT_FALSE(render::write_png(tmp("wrong.png").string(), wrong, &err));
  EXPECT_FALSE(render::write_png("/nonexistent-dir/x.png", gradient(2, 2), &err));
}

TEST(GoldenCompare, Tolerance) {
  render::Image a = gradient(20, 10), b = a;
  CompareResult same = compare_images(a, b);
  EXPECT_TRUE(same.ok);
  EXPECT_EQ(same.mismatched, 0u);
  EXPECT_EQ(same.max_diff, 0);
  // Every pixel off by 8: still within the per-channel tolerance.
  for (auto& v : b.rgba) v = static_cast<uint8_t>(v < 248 ? v + 8 : v - 8);
  EXPECT_TRUE(compare_images(a, b).ok);
  EXPECT_EQ(compare_images(a, b).max_diff, 8);
  // One pixel of 200 way off is 0.5% (allowed: need >= 99.5%); two are not.
  b = a;
  b.rgba[0] ^= 0x80;
  EXPECT_TRUE(compare_images(a, b).ok);
  b.rgba[4] ^= 0x80;
  CompareResult two = compare_images(a, b);
  EXPECT_FALSE(two.ok);
  EXPECT_EQ(two.mismatched, 2u);
  render::Image d = diff_image(a, b);
  ASSERT_EQ(d.width, 20);
  EXPECT_EQ(d.rgba[0], 255);  // marked red
  EXPECT_EQ(d.rgba[1], 0);
  EXPECT_FALSE(compare_images(a, gradient(10, 20)).ok);
  EXPECT_FALSE(compare_images(a, gradient(10, 20)).same_size);
}

TEST(GoldenCompare, MissingGoldenWritesActual) {
  if (update_requested()) GTEST_SKIP() << "SLV_UPDATE_GOLDEN is set";
  GoldenCheck g = check_golden(gradient(4, 4), tmp("no-such-golden.png").string(), SLV_GOLDEN_OUT);
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(fs::exists(tmp("no-such-golden.actual.png"))) << g.message;
}

TEST(EmbeddedShaders, AllProgramsPresent) {
  for (const char* n : {"lighting.glsl", "surface.vert.glsl", "surface.frag.glsl", "line.vert.glsl",
                        "line.geom.glsl", "color.frag.glsl", "point.geom.glsl", "point.frag.glsl"})
    EXPECT_FALSE(shaders::source(n).empty()) << n;
  EXPECT_TRUE(shaders::source("nope.glsl").empty());
  EXPECT_NE(shaders::source("lighting.glsl").find("slv_shade"), std::string_view::npos);
}

}  // namespace
}  // namespace slv::golden
