// A cube assembled from one unit square instanced six times (the issue's acceptance
// scene), as merge pieces.
#pragma once

#include <glm/gtc/matrix_transform.hpp>

#include "algorithms/container/merge.h"
#include "quadedge/checks.h"
#include "quadedge/traverse.h"

namespace slv::algo::test {

// Unit square in z = 0, counterclockwise seen from +z.
inline qe::PolygonSoup square() {
  qe::PolygonSoup s;
  s.positions = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
  s.add_facet({0, 1, 2, 3});
  return s;
}

// The six side transforms (outward normals).
inline std::vector<glm::dmat4> cube_sides() {
  const double h = M_PI / 2;
  const glm::dmat4 I(1.0);
  auto T = [&](double x, double y, double z) { return glm::translate(I, glm::dvec3(x, y, z)); };
  auto R = [&](const glm::dmat4& m, double a, glm::dvec3 axis) { return glm::rotate(m, a, axis); };
  return {T(0, 0, 0.5), R(T(0, 0, -0.5), 2 * h, {1, 0, 0}), R(T(0.5, 0, 0), h, {0, 1, 0}),
          R(T(-0.5, 0, 0), -h, {0, 1, 0}), R(T(0, 0.5, 0), -h, {1, 0, 0}), R(T(0, -0.5, 0), h, {1, 0, 0})};
}

inline std::vector<MergePiece> cube_pieces(const qe::PolygonSoup& sq, int leave_out = -1) {
  std::vector<MergePiece> p;
  const auto sides = cube_sides();
  for (int i = 0; i < 6; ++i)
    if (i != leave_out) p.push_back({&sq, sides[i], "square#" + std::to_string(i)});
  return p;
}

// Signed volume (divergence theorem over fan triangles): > 0 when facets face outward.
inline double signed_volume(const qe::Mesh& m) {
  double v = 0;
  qe::for_each_facet(m, [&](qe::Index f) {
    const qe::QEdge e0 = m.face_edge(f);
    const glm::dvec3 a = m.position[m.org(e0)];
    for (qe::QEdge e = m.lnext(e0); m.lnext(e) != e0; e = m.lnext(e))
      v += glm::dot(a, glm::cross(m.position[m.org(e)], m.position[m.dest(e)])) / 6.0;
  });
  return v;
}

}  // namespace slv::algo::test
