#include "shapes.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>
#include <unordered_map>

namespace slv::test {

qe::Mesh to_mesh(const qe::PolygonSoup& soup) {
  qe::Mesh m;
  qe::build_mesh(soup, m);
  return m;
}

qe::PolygonSoup cube() {
  qe::PolygonSoup s;
  for (int i = 0; i < 8; ++i) s.positions.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  s.add_facet({0, 2, 3, 1});
  s.add_facet({4, 5, 7, 6});
  s.add_facet({0, 1, 5, 4});
  s.add_facet({2, 6, 7, 3});
  s.add_facet({0, 4, 6, 2});
  s.add_facet({1, 3, 7, 5});
  return s;
}

qe::PolygonSoup octahedron() {
  qe::PolygonSoup s;
  s.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  s.add_facet({0, 2, 4});
  s.add_facet({2, 1, 4});
  s.add_facet({1, 3, 4});
  s.add_facet({3, 0, 4});
  s.add_facet({2, 0, 5});
  s.add_facet({1, 2, 5});
  s.add_facet({3, 1, 5});
  s.add_facet({0, 3, 5});
  return s;
}

qe::PolygonSoup seed_tetrahedron() {
  qe::PolygonSoup s;
  s.positions = {{1, -1, 1}, {-1, 1, 1}, {1, 1, -1}, {-1, -1, -1}};  // v1 v2 v3 v4
  s.add_facet({1, 0, 2});
  s.add_facet({3, 2, 0});
  s.add_facet({2, 3, 1});
  s.add_facet({0, 1, 3});
  s.vertex_corner = {1, 0, 0, 0};
  s.edge_tags = {{0, 1, 0.0f}, {0, 2, 2.0f}, {0, 3, 1e30f}};
  return s;
}

qe::PolygonSoup open_grid(int n) {
  qe::PolygonSoup s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.positions.push_back({double(i), double(j), 0.1 * std::sin(i + 2.0 * j)});
  auto id = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return s;
}

qe::PolygonSoup fan_disk(int k) {
  qe::PolygonSoup s;
  s.positions.push_back({0, 0, 0.3});
  for (int i = 0; i < k; ++i) {
    const double a = 2 * std::numbers::pi * i / k, b = 2 * std::numbers::pi * (i + 0.5) / k;
    s.positions.push_back({std::cos(a), std::sin(a), 0.1 * (i % 2)});
    s.positions.push_back({1.6 * std::cos(b), 1.6 * std::sin(b), -0.2});
  }
  for (int i = 0; i < k; ++i) {
    const uint32_t r = 1 + 2 * i, m = 2 + 2 * i, r1 = 1 + 2 * ((i + 1) % k);
    s.add_facet({0, r, m, r1});
  }
  return s;
}

qe::PolygonSoup prism(int n) {
  qe::PolygonSoup s;
  for (int z = 0; z < 2; ++z)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      s.positions.push_back({std::cos(a), std::sin(a), z ? 1.0 : -1.0});
    }
  std::vector<uint32_t> bottom, top;
  for (int i = 0; i < n; ++i) {
    bottom.push_back(uint32_t(n - 1 - i));
    top.push_back(uint32_t(n + i));
  }
  s.add_facet(bottom.data(), bottom.size());
  s.add_facet(top.data(), top.size());
  for (int i = 0; i < n; ++i) {
    const uint32_t a = i, b = (i + 1) % n;
    s.add_facet({a, b, b + uint32_t(n), a + uint32_t(n)});
  }
  return s;
}

qe::PolygonSoup torus(int nu, int nv, double R, double r) {
  qe::PolygonSoup s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      s.positions.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return uint32_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return s;
}

qe::PolygonSoup genus2() {
  // A 5 x 3 block of cells with cells (1,1) and (3,1) removed, extruded to a slab.
  const int W = 5, H = 3;
  auto inside = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < W && j < H && !(j == 1 && (i == 1 || i == 3));
  };
  qe::PolygonSoup s;
  std::map<std::tuple<int, int, int>, uint32_t> ids;
  auto vid = [&](int i, int j, int z) {
    auto key = std::make_tuple(i, j, z);
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    const uint32_t id = uint32_t(s.positions.size());
    s.positions.push_back({double(i), double(j) + 0.1 * i * z, double(z)});
    ids[key] = id;
    return id;
  };
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      if (!inside(i, j)) continue;
      s.add_facet({vid(i, j, 1), vid(i + 1, j, 1), vid(i + 1, j + 1, 1), vid(i, j + 1, 1)});
      s.add_facet({vid(i, j, 0), vid(i, j + 1, 0), vid(i + 1, j + 1, 0), vid(i + 1, j, 0)});
      // Walls on the cell edges that face outside, p -> q counter-clockwise around the cell.
      const int px[4] = {i, i + 1, i + 1, i}, py[4] = {j, j, j + 1, j + 1};
      const int nx[4] = {i, i + 1, i, i - 1}, ny[4] = {j - 1, j, j + 1, j};
      for (int k = 0; k < 4; ++k) {
        if (inside(nx[k], ny[k])) continue;
        const int qx = px[(k + 1) % 4], qy = py[(k + 1) % 4];
        s.add_facet({vid(px[k], py[k], 0), vid(qx, qy, 0), vid(qx, qy, 1), vid(px[k], py[k], 1)});
      }
    }
  return s;
}

qe::PolygonSoup triangulated(const qe::PolygonSoup& in) {
  qe::PolygonSoup s = in;
  s.facet_start.assign(1, 0);
  s.facet_vertices.clear();
  for (size_t f = 0; f < in.facet_count(); ++f) {
    const uint32_t b = in.facet_start[f], n = in.facet_start[f + 1] - b;
    for (uint32_t i = 1; i + 1 < n; ++i)
      s.add_facet({in.facet_vertices[b], in.facet_vertices[b + i], in.facet_vertices[b + i + 1]});
  }
  return s;
}

qe::PolygonSoup regular_triangle_grid(int n) {
  qe::PolygonSoup s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.positions.push_back({i + 0.5 * j, j * std::sqrt(3.0) / 2, 0.0});
  auto id = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.add_facet({id(i, j), id(i + 1, j), id(i, j + 1)});
      s.add_facet({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

namespace {
qe::PolygonSoup with_tags(qe::PolygonSoup s, std::vector<qe::EdgeTag> tags) {
  s.edge_tags = std::move(tags);
  return s;
}
}  // namespace

std::vector<Shape> catmark_shapes() {
  std::vector<Shape> v;
  v.push_back({"cube", cube()});
  v.push_back({"cube_crease_0.5", with_tags(cube(), {{0, 2, 0.5f}, {2, 3, 0.5f}, {3, 1, 0.5f}, {1, 0, 0.5f}})});
  v.push_back({"cube_crease_1.3", with_tags(cube(), {{0, 2, 1.3f}, {2, 3, 1.3f}, {3, 1, 1.3f}, {1, 0, 1.3f}})});
  v.push_back({"cube_crease_2", with_tags(cube(), {{0, 2, 2.0f}, {2, 3, 2.0f}, {3, 1, 2.0f}, {1, 0, 2.0f}})});
  v.push_back({"cube_crease_inf", with_tags(cube(), {{0, 2, 10.0f}, {2, 3, 10.0f}, {3, 1, 10.0f}, {1, 0, 10.0f}})});
  v.push_back({"cube_crease_mixed", with_tags(cube(), {{0, 2, 0.5f}, {2, 3, 1.3f}, {3, 1, 2.0f}, {1, 0, 10.0f}, {4, 5, 2.7f}})});
  {
    qe::PolygonSoup s = cube();
    s.vertex_corner = {1, 0, 0, 0, 0, 0, 0, 1};
    s.vertex_sharpness = {0, 0, 1.5f, 0, 0, 0.4f, 0, 0};
    v.push_back({"cube_corners", s});
  }
  v.push_back({"cube_dart", with_tags(cube(), {{0, 1, 10.0f}})});
  v.push_back({"cube_three_edges_corner", with_tags(cube(), {{0, 1, 10.0f}, {0, 2, 10.0f}, {0, 4, 10.0f}})});
  v.push_back({"open_grid", open_grid(4)});
  v.push_back({"open_grid_crease", with_tags(open_grid(4), {{6, 7, 1.6f}, {7, 8, 10.0f}})});
  v.push_back({"valence3", fan_disk(3)});
  v.push_back({"valence5", fan_disk(5)});
  v.push_back({"valence8", fan_disk(8)});
  v.push_back({"pentagon_prism", prism(5)});
  v.push_back({"triangle_prism", prism(3)});
  v.push_back({"torus", torus(6, 5)});
  v.push_back({"genus2", genus2()});
  return v;
}

std::vector<Shape> loop_shapes() {
  std::vector<Shape> v;
  v.push_back({"octahedron", octahedron()});
  v.push_back({"tetrahedron_seed", seed_tetrahedron()});
  v.push_back({"tri_cube", triangulated(cube())});
  v.push_back({"tri_cube_crease_0.5", with_tags(triangulated(cube()), {{0, 2, 0.5f}, {2, 3, 0.5f}, {3, 1, 0.5f}, {1, 0, 0.5f}})});
  v.push_back({"tri_cube_crease_1.3", with_tags(triangulated(cube()), {{0, 2, 1.3f}, {2, 3, 1.3f}, {3, 1, 1.3f}, {1, 0, 1.3f}})});
  v.push_back({"tri_cube_crease_inf", with_tags(triangulated(cube()), {{0, 2, 10.f}, {2, 3, 10.f}, {3, 1, 10.f}, {1, 0, 10.f}})});
  v.push_back({"octahedron_dart", with_tags(octahedron(), {{0, 4, 10.0f}})});
  {
    qe::PolygonSoup s = octahedron();
    s.vertex_corner = {0, 0, 0, 0, 1, 0};
    s.vertex_sharpness = {0.6f, 0, 0, 0, 0, 0};
    v.push_back({"octahedron_corners", s});
  }
  v.push_back({"open_tri_grid", triangulated(open_grid(4))});
  v.push_back({"tri_valence5", triangulated(fan_disk(5))});
  v.push_back({"tri_valence8", triangulated(fan_disk(8))});
  v.push_back({"tri_torus", triangulated(torus(6, 5))});
  v.push_back({"tri_genus2", triangulated(genus2())});
  return v;
}

double bbox_diagonal(const std::vector<glm::dvec3>& p) {
  if (p.empty()) return 0.0;
  glm::dvec3 lo = p[0], hi = p[0];
  for (const auto& q : p) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  return glm::length(hi - lo);
}

double max_matched_distance(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b, double radius,
                            std::string* why, std::vector<uint32_t>* match) {
  if (a.size() != b.size()) {
    if (why) *why = "sizes differ: " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
    return -1.0;
  }
  if (match) match->clear();
  const double h = radius;
  auto key = [&](const glm::dvec3& p) {
    return std::make_tuple(int64_t(std::floor(p.x / h)), int64_t(std::floor(p.y / h)), int64_t(std::floor(p.z / h)));
  };
  std::map<std::tuple<int64_t, int64_t, int64_t>, std::vector<uint32_t>> grid;
  for (uint32_t i = 0; i < b.size(); ++i) grid[key(b[i])].push_back(i);
  std::vector<uint8_t> used(b.size(), 0);
  double worst = 0.0;
  for (uint32_t i = 0; i < a.size(); ++i) {
    auto [x, y, z] = key(a[i]);
    double best = 1e300;
    uint32_t bi = UINT32_MAX;
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({x + dx, y + dy, z + dz});
          if (it == grid.end()) continue;
          for (uint32_t j : it->second) {
            const double d = glm::length(a[i] - b[j]);
            if (d < best) { best = d; bi = j; }
          }
        }
    if (bi == UINT32_MAX) {
      if (why) *why = "point " + std::to_string(i) + " has no partner within the search radius";
      return -1.0;
    }
    if (used[bi]) {
      if (why) *why = "oracle point " + std::to_string(bi) + " matched twice";
      return -1.0;
    }
    used[bi] = 1;
    if (match) match->push_back(bi);
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace slv::test
