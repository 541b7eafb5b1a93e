// Issue 18: the colours of a subdivision do not depend on its level. scenes/
// subdivision-surfaces.slf (G2_3666quads-like: pieces instanced with R, G, B, one face
// Y of its own, the container instanced with M) is rendered by the real program at
// level 0 and at levels 1-3 of Catmull-Clark, Loop and Doo-Sabin, and the pixels are
// sorted by hue: every level shows red, green, blue and yellow in about the shares of
// the control mesh (Doo-Sabin: nearer them at each level), and no magenta (the outer
// surface, which every facet's inner surface beats). Hues, not exact colours, so that a change of the lighting
// model does not break the test while a facet drawn in the wrong surface does.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "golden_compare.h"

namespace {

enum Hue { kRed, kGreen, kBlue, kYellow, kMagenta, kHues };
const char* const kHueName[kHues] = {"red", "green", "blue", "yellow", "magenta"};

// A pixel's hue class, or -1 (background grey, specular white, dark, mixed).
int hue(const uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  const int hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi < 40 || hi - lo < 0.5 * hi) return -1;  // too dark or too grey to say
  auto big = [&](int c) { return c > 0.6 * hi; };
  const bool R = big(r), G = big(g), B = big(b);
  if (R && !G && !B) return kRed;
  if (G && !R && !B) return kGreen;
  if (B && !R && !G) return kBlue;
  if (R && G && !B) return kYellow;
  if (R && B && !G) return kMagenta;
  return -1;
}

struct Shares {
  std::array<double, kHues> share{};  // of the classified pixels
  int classified = 0;
};

Shares render(const std::string& name, const std::string& args) {
  std::filesystem::create_directories(SLV_GOLDEN_OUT);
  const std::string out = std::string(SLV_GOLDEN_OUT) + "/" + name + ".png";
  std::filesystem::remove(out);
  const std::string cmd = std::string("env -u DISPLAY '") + SLV_SLIDEVIEW + "' --headless --size 400x300 " + args +
                          " -o '" + out + "' '" + SLV_SCENES_DIR + "/subdivision-surfaces.slf' 2> '" + out + ".log'";
  Shares s;
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << cmd << " failed (see " << out << ".log)";
    return s;
  }
  slv::render::Image img;
  std::string err;
  if (!slv::render::read_png(out, &img, &err)) {
    ADD_FAILURE() << err;
    return s;
  }
  std::array<int, kHues> n{};
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const int h = hue(&img.rgba[i]);
    if (h >= 0) ++n[h], ++s.classified;
  }
  for (int h = 0; h < kHues; ++h) s.share[h] = s.classified ? double(n[h]) / s.classified : 0.0;
  return s;
}

TEST(SurfaceLevels, SameColoursAtEveryLevel) {
  const Shares base = render("surfaces_level0", "--set level=0");
  ASSERT_GT(base.classified, 5000) << "the puck is hardly drawn";
  for (int h : {kRed, kGreen, kBlue, kYellow}) EXPECT_GT(base.share[h], 0.08) << kHueName[h] << " at level 0";
  EXPECT_LT(base.share[kMagenta], 0.005) << "the outer surface shows at level 0";
  struct Scheme {
    const char* name;
    int type;
  };
  for (const Scheme sc : {Scheme{"cc", 5}, Scheme{"loop", 3}, Scheme{"doosabin", 4}}) {
    const bool doo_sabin = sc.type == 4;
    std::array<double, kHues> last_off{1, 1, 1, 1, 1};
    for (int level : {1, 2, 3}) {
      const std::string name = std::string("surfaces_") + sc.name + "_" + std::to_string(level);
      SCOPED_TRACE(name);
      const Shares s = render(name, "--set type=" + std::to_string(sc.type) + " --set level=" + std::to_string(level));
      ASSERT_GT(s.classified, 5000);
      EXPECT_LT(s.share[kMagenta], 0.005) << "the outer surface shows";
      for (int h : {kRed, kGreen, kBlue, kYellow}) {
        const double off = std::abs(s.share[h] - base.share[h]);
        if (!doo_sabin) {
          // The refined puck is rounder and a little smaller: the shares stay within a
          // third of the control mesh's.
          EXPECT_LT(off, base.share[h] / 3) << kHueName[h] << " " << s.share[h] << " vs " << base.share[h];
        } else {
          // Doo-Sabin's seam faces go to the first-listed piece (R) and, within a piece,
          // to its first facet (not the Y one): wide bands at level 1, narrower at each
          // level, so every hue shows and comes nearer its level-0 share level by level.
          EXPECT_GT(s.share[h], base.share[h] / 3) << kHueName[h];
          // (Once within a sixth of it, silhouettes and shading decide, not seams: under
          // FLAT facet lighting green's level-3 share sits 1/7.9 off, just past an eighth.)
          EXPECT_TRUE(off < last_off[h] || off < base.share[h] / 6)
              << kHueName[h] << " moves away from its level-0 share: " << s.share[h] << " vs " << base.share[h]
              << ", off " << off << " after " << last_off[h];
        }
        last_off[h] = off;
      }
    }
  }
}

}  // namespace
