// Golden-image comparison shared by every golden test (renderer-level here, scene
// level in the lead's tests). The tolerance absorbs rasteriser differences between
// contexts (OSMesa vs EGL, llvmpipe versions) but not a wrong picture:
//   a pixel matches if every channel differs by at most `per_channel`;
//   an image matches if at least `min_fraction` of its pixels match.
// SLV_UPDATE_GOLDEN=1 in the environment writes the actual image as the new golden.
#pragma once

#include <cstddef>
#include <string>

#include "render/png_io.h"

namespace slv::golden {

struct Tolerance {
  int per_channel = 8;         // 0..255
  double min_fraction = 0.995; // of all pixels
};

struct CompareResult {
  bool same_size = false;
  size_t pixels = 0, mismatched = 0;
  int max_diff = 0;            // largest channel difference anywhere
  double fraction_ok = 0.0;
  bool ok = false;
  std::string summary;         // one line for test output
};

CompareResult compare_images(const render::Image& actual, const render::Image& expected,
                             const Tolerance& tol = {});

// Red where a pixel is out of tolerance, the expected image dimmed elsewhere.
render::Image diff_image(const render::Image& actual, const render::Image& expected,
                         const Tolerance& tol = {});

struct GoldenCheck {
  bool ok = false;
  bool updated = false;  // SLV_UPDATE_GOLDEN wrote the golden
  std::string message;
};

// Compares `actual` with the PNG at golden_path. On mismatch (or a missing golden)
// writes <out_dir>/<stem>.actual.png and <stem>.diff.png and says where.
GoldenCheck check_golden(const render::Image& actual, const std::string& golden_path,
                         const std::string& out_dir, const Tolerance& tol = {});

bool update_requested();  // SLV_UPDATE_GOLDEN is set to something other than 0

}  // namespace slv::golden
