// Small polygon soups shared by the kernel tests.
#pragma once

#include <cmath>

#include "quadedge/builder.h"

namespace slv::qe::test {

// The seed's tetrahedron (spec "Mesh Nodes"), vertex ids v1..v4 -> 0..3.
inline PolygonSoup seed_tetrahedron() {
  PolygonSoup s;
  s.positions = {{1, -1, 1}, {-1, 1, 1}, {1, 1, -1}, {-1, -1, -1}};
  s.add_facet({1, 0, 2});
  s.add_facet({3, 2, 0});
  s.add_facet({2, 3, 1});
  s.add_facet({0, 1, 3});
  return s;
}

// Unit cube, outward counterclockwise quads.
inline PolygonSoup cube() {
  PolygonSoup s;
  for (int i = 0; i < 8; ++i) s.positions.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  s.add_facet({0, 2, 3, 1});  // z = 0
  s.add_facet({4, 5, 7, 6});  // z = 1
  s.add_facet({0, 1, 5, 4});  // y = 0
  s.add_facet({2, 6, 7, 3});  // y = 1
  s.add_facet({0, 4, 6, 2});  // x = 0
  s.add_facet({1, 3, 7, 5});  // x = 1
  return s;
}

inline PolygonSoup octahedron() {
  PolygonSoup s;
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

// n x m quads on the unit square, (n+1)(m+1) vertices.
inline PolygonSoup grid(int n, int m) {
  PolygonSoup s;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) s.positions.push_back({double(i) / n, double(j) / m, 0.0});
  auto id = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return s;
}

// n x m quad torus (genus 1): nm vertices, 2nm edges, nm facets. Vertex offset `base`.
inline void add_torus(PolygonSoup& s, int n, int m, glm::dvec3 offset = {}) {
  const uint32_t base = uint32_t(s.positions.size());
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = 6.283185307179586 * i / n, v = 6.283185307179586 * j / m;
      s.positions.push_back(offset + glm::dvec3((2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)));
    }
  auto id = [&](int i, int j) { return base + uint32_t(((j + m) % m) * n + (i + n) % n); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
}

}  // namespace slv::qe::test
