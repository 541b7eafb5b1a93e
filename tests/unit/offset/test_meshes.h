// Small input meshes for the offset tests, built through the kernel's builder.
#pragma once

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "quadedge/builder.h"
#include "quadedge/checks.h"
#include "quadedge/mesh.h"
#include "quadedge/traverse.h"

namespace slv::test {

inline qe::Mesh build(const qe::PolygonSoup& soup) {
  qe::Mesh m;
  const qe::BuildReport r = qe::build_mesh(soup, m);
  EXPECT_TRUE(r.ok()) << r.summary();
  return m;
}

// The unit square in z = 0, counter-clockwise seen from +z.
inline qe::Mesh quad_mesh() {
  qe::PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.add_facet({0, 1, 2, 3});
  return build(s);
}

// The cube [-1, 1]^3, facets outward.
inline qe::Mesh cube_mesh() {
  qe::PolygonSoup s;
  for (int i = 0; i < 8; ++i)
    s.positions.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  s.add_facet({0, 2, 3, 1});  // z = -1
  s.add_facet({4, 5, 7, 6});  // z = +1
  s.add_facet({0, 1, 5, 4});  // y = -1
  s.add_facet({2, 6, 7, 3});  // y = +1
  s.add_facet({0, 4, 6, 2});  // x = -1
  s.add_facet({1, 3, 7, 5});  // x = +1
  return build(s);
}

// An nx by ny grid of unit quads in z = 0 (open), counter-clockwise from +z.
inline qe::Mesh grid_mesh(int nx, int ny) {
  qe::PolygonSoup s;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) s.positions.push_back({double(i), double(j), 0.0});
  auto id = [&](int i, int j) { return uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return build(s);
}

// The octahedron with vertices at +-1 on the axes, facets outward.
inline qe::Mesh octahedron_mesh() {
  qe::PolygonSoup s;
  s.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const uint32_t px = 0, nx = 1, py = 2, ny = 3, pz = 4, nz = 5;
  s.add_facet({px, py, pz});
  s.add_facet({py, nx, pz});
  s.add_facet({nx, ny, pz});
  s.add_facet({ny, px, pz});
  s.add_facet({py, px, nz});
  s.add_facet({nx, py, nz});
  s.add_facet({ny, nx, nz});
  s.add_facet({px, ny, nz});
  return build(s);
}

// Signed volume enclosed by a closed mesh (fan-triangulated facets, divergence theorem).
inline double signed_volume(const qe::Mesh& m) {
  double v = 0;
  qe::for_each_facet(m, [&](qe::Index f) {
    std::vector<glm::dvec3> p;
    for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(f))) p.push_back(m.position[m.org(e)]);
    for (size_t i = 1; i + 1 < p.size(); ++i)
      v += glm::dot(p[0], glm::cross(p[i], p[i + 1])) / 6.0;
  });
  return v;
}

}  // namespace slv::test
