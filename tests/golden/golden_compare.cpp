#include "golden_compare.h"

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <filesystem>

namespace slv::golden {

namespace fs = std::filesystem;

bool update_requested() {
  const char* v = std::getenv("SLV_UPDATE_GOLDEN");
  return v && *v && std::string(v) != "0";
}

CompareResult compare_images(const render::Image& a, const render::Image& e, const Tolerance& tol) {
  CompareResult r;
  char buf[192];
  if (a.width != e.width || a.height != e.height || a.empty() ||
      a.rgba.size() != e.rgba.size()) {
    std::snprintf(buf, sizeof buf, "size differs: actual %dx%d, expected %dx%d", a.width,
                  a.height, e.width, e.height);
    r.summary = buf;
    return r;
  }
  r.same_size = true;
  r.pixels = static_cast<size_t>(a.width) * static_cast<size_t>(a.height);
  for (size_t p = 0; p < r.pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, std::abs(int(a.rgba[p * 4 + c]) - int(e.rgba[p * 4 + c])));
    r.max_diff = std::max(r.max_diff, worst);
    if (worst > tol.per_channel) ++r.mismatched;
  }
  r.fraction_ok = 1.0 - static_cast<double>(r.mismatched) / static_cast<double>(r.pixels);
  r.ok = r.fraction_ok >= tol.min_fraction;
  std::snprintf(buf, sizeof buf,
                "%zu of %zu pixels differ by more than %d (%.3f%% within; need %.3f%%), max diff %d",
                r.mismatched, r.pixels, tol.per_channel, 100.0 * r.fraction_ok,
                100.0 * tol.min_fraction, r.max_diff);
  r.summary = buf;
  return r;
}

render::Image diff_image(const render::Image& a, const render::Image& e, const Tolerance& tol) {
  render::Image d;
  if (a.width != e.width || a.height != e.height || a.rgba.size() != e.rgba.size()) return d;
  d.width = a.width;
  d.height = a.height;
  d.rgba.resize(a.rgba.size());
  for (size_t p = 0; p < a.rgba.size() / 4; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, std::abs(int(a.rgba[p * 4 + c]) - int(e.rgba[p * 4 + c])));
    uint8_t* o = &d.rgba[p * 4];
    if (worst > tol.per_channel) {
      o[0] = 255; o[1] = 0; o[2] = 0;
    } else {
      for (int c = 0; c < 3; ++c) o[c] = static_cast<uint8_t>(e.rgba[p * 4 + c] / 4);
    }
    o[3] = 255;
  }
  return d;
}

GoldenCheck check_golden(const render::Image& actual, const std::string& golden_path,
                         const std::string& out_dir, const Tolerance& tol) {
  GoldenCheck g;
  std::string err;
  if (update_requested()) {
    std::error_code ec;
    fs::create_directories(fs::path(golden_path).parent_path(), ec);
    g.ok = render::write_png(golden_path, actual, &err);
    g.updated = g.ok;
    g.message = g.ok ? "updated " + golden_path : err;
    return g;
  }
  const std::string stem = fs::path(golden_path).stem().string();
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  const std::string actual_path = (fs::path(out_dir) / (stem + ".actual.png")).string();
  render::Image expected;
  if (!render::read_png(golden_path, &expected, &err)) {
    render::write_png(actual_path, actual, nullptr);
    g.message = "no golden image (" + err + "); actual written to " + actual_path +
                " (run with SLV_UPDATE_GOLDEN=1 to accept it)";
    return g;
  }
  CompareResult r = compare_images(actual, expected, tol);
  g.ok = r.ok;
  g.message = golden_path + ": " + r.summary;
  if (!r.ok) {
    render::write_png(actual_path, actual, nullptr);
    const std::string diff_path = (fs::path(out_dir) / (stem + ".diff.png")).string();
    render::Image d = diff_image(actual, expected, tol);
    if (!d.empty()) render::write_png(diff_path, d, nullptr);
    g.message += "; wrote " + actual_path + (d.empty() ? "" : " and " + diff_path);
  }
  return g;
}

}  // namespace slv::golden
