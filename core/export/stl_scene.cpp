#include "export/stl_scene.h"

#include <algorithm>
#include <cstring>

namespace slv::exporter {

std::string write_stl_scene(const ExportView& v) {
  const size_t n = v.triangle_count();
  std::string o(80, '\0');
  const std::string header = "slideview scene export, " + std::to_string(v.items.size()) + " surface(s)";
  std::memcpy(o.data(), header.data(), std::min<size_t>(header.size(), 80));
  o.reserve(84 + 50 * n);
  auto u32 = [&](uint32_t x) {
    for (int i = 0; i < 4; ++i) o += static_cast<char>((x >> (8 * i)) & 0xFF);
  };
  auto vec = [&](const glm::dvec3& p) {
    for (int i = 0; i < 3; ++i) {
      const float f = static_cast<float>(p[i]);
      uint32_t bits;
      std::memcpy(&bits, &f, 4);
      u32(bits);
    }
  };
  u32(static_cast<uint32_t>(n));
  for (const ExportItem& it : v.items) {
    const bool flip = it.mirrors();
    for (const ExportItem::Part& p : it.parts)
      for (size_t t = p.first_triangle; t < size_t(p.first_triangle) + p.triangle_count; ++t) {
        const glm::dvec3 a = world_position(it, it.corner(t, 0)), b = world_position(it, it.corner(t, flip ? 2 : 1)),
                         c = world_position(it, it.corner(t, flip ? 1 : 2));
        vec(triangle_normal(a, b, c));
        vec(a);
        vec(b);
        vec(c);
        o += std::string(2, '\0');  // attribute byte count
      }
  }
  return o;
}

}  // namespace slv::exporter
