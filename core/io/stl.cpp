// STL, ascii and binary. STL has no shared vertices: identical ones are welded.
#include <array>
#include <cstring>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace slv::io {

namespace {

void put_f32(std::string& out, float v) {
  char b[4];
  std::memcpy(b, &v, 4);
  out.append(b, 4);
}

struct KeyHash {
  size_t operator()(const std::array<float, 3>& k) const {
    uint32_t b[3];
    std::memcpy(b, k.data(), 12);
    uint64_t h = b[0] * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + b[1] * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + b[2] * 0x94D049BB133111EBull;
    return size_t(h ^ (h >> 32));
  }
};

// Welds corners with bit-identical coordinates (+0 and -0 are the same point).
class Welder {
 public:
  explicit Welder(qe::PolygonSoup& s) : s_(s) { s_.facet_start.assign(1, 0); }
  void triangle(const std::array<std::array<float, 3>, 3>& t) {
    uint32_t v[3];
    for (int i = 0; i < 3; ++i) {
      std::array<float, 3> k = t[i];
      for (float& c : k) c = c == 0.0f ? 0.0f : c;
      auto [it, fresh] = map_.try_emplace(k, uint32_t(s_.positions.size()));
      if (fresh) s_.positions.push_back({k[0], k[1], k[2]});
      v[i] = it->second;
    }
    s_.add_facet(v, 3);
  }
  void reserve(size_t triangles) { map_.reserve(triangles / 2 + 16); }

 private:
  qe::PolygonSoup& s_;
  std::unordered_map<std::array<float, 3>, uint32_t, KeyHash> map_;
};

}  // namespace

std::string write_stl(const qe::PolygonSoup& s) {
  std::string out(80, '\0');
  std::memcpy(out.data(), "slideview binary STL", 20);
  uint32_t count = 0;
  for (size_t f = 0; f < s.facet_count(); ++f)
    if (s.facet_start[f + 1] - s.facet_start[f] >= 3) count += s.facet_start[f + 1] - s.facet_start[f] - 2;
  char b[4];
  std::memcpy(b, &count, 4);
  out.append(b, 4);
  out.reserve(out.size() + 50 * size_t(count));
  for (size_t f = 0; f < s.facet_count(); ++f) {
    const uint32_t first = s.facet_start[f], end = s.facet_start[f + 1];
    for (uint32_t i = first + 1; i + 1 < end; ++i) {
      const glm::dvec3& a = s.positions[s.facet_vertices[first]];
      const glm::dvec3& p = s.positions[s.facet_vertices[i]];
      const glm::dvec3& q = s.positions[s.facet_vertices[i + 1]];
      glm::dvec3 n = glm::cross(p - a, q - a);
      const double len = glm::length(n);
      if (len > 0) n /= len;
      for (int k = 0; k < 3; ++k) put_f32(out, float(n[k]));
      for (const glm::dvec3* v : {&a, &p, &q})
        for (int k = 0; k < 3; ++k) put_f32(out, float((*v)[k]));
      out.append(2, '\0');
    }
  }
  return out;
}

bool read_stl(std::string_view data, qe::PolygonSoup& s, std::string* error, const std::string& name) {
  s.clear();
  Welder weld(s);
  // Binary when the size matches the triangle count (ascii files start with "solid"
  // too, but some binary ones do as well, so the size decides).
  if (data.size() >= 84) {
    uint32_t count;
    std::memcpy(&count, data.data() + 80, 4);
    if (84 + 50 * uint64_t(count) == data.size()) {
      weld.reserve(count);
      s.facet_vertices.reserve(3 * size_t(count));
      for (uint32_t t = 0; t < count; ++t) {
        const char* p = data.data() + 84 + 50 * size_t(t) + 12;
        std::array<std::array<float, 3>, 3> tri;
        std::memcpy(tri.data(), p, 36);
        weld.triangle(tri);
      }
      return true;
    }
  }
  detail::Scanner sc(data);
  std::string_view line;
  auto fail = [&](const std::string& msg) {
    if (error) *error = detail::where(name, sc.line()) + msg;
    s.clear();
    return false;
  };
  bool started = false;
  std::array<std::array<float, 3>, 3> tri;
  int corners = -1;  // -1: outside a facet
  while (sc.next_line(line)) {
    std::string_view rest = line;
    const std::string_view key = detail::token(rest);
    if (key.empty()) continue;
    if (!started) {
      if (key != "solid") return fail("neither a binary STL (size does not match) nor ascii ('solid' expected)");
      started = true;
    } else if (key == "facet") {
      if (corners != -1) return fail("'facet' inside a facet");
      corners = 0;
    } else if (key == "vertex") {
      if (corners < 0 || corners >= 3) return fail("'vertex' outside a facet or more than 3 in one");
      for (int k = 0; k < 3; ++k) {
        double v;
        const std::string_view t = detail::token(rest);
        if (!detail::parse_double(t, v)) return fail("bad coordinate '" + std::string(t) + "'");
        tri[corners][k] = float(v);
      }
      ++corners;
    } else if (key == "endfacet") {
      if (corners != 3) return fail("a facet needs exactly 3 vertices");
      weld.triangle(tri);
      corners = -1;
    } else if (key == "endsolid") {
      if (corners != -1) return fail("'endsolid' inside a facet");
      return true;
    } else if (key != "outer" && key != "endloop") {
      return fail("unexpected '" + std::string(key) + "'");
    }
  }
  if (!started) return fail("empty file");
  return fail("missing 'endsolid'");
}

}  // namespace slv::io
