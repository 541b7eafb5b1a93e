// The only CGAL translation unit of the offset module: exact triangle predicates.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>

#include "algorithms/offset/self_intersections.h"

namespace slv::algo::offset_detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;
using T = K::Triangle_3;
using S = K::Segment_3;

P pt(const glm::dvec3& v) { return P(v.x, v.y, v.z); }

}  // namespace

bool triangle_degenerate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return CGAL::collinear(pt(a), pt(b), pt(c));
}

bool triangles_intersect(const glm::dvec3 a[3], const uint32_t ia[3], const glm::dvec3 b[3],
                         const uint32_t ib[3]) {
  // Put the shared vertices first, in the same order in both triangles.
  int ma[3] = {0, 1, 2}, mb[3] = {0, 1, 2};
  int shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ia[i] == ib[j]) {
        std::swap(ma[shared], ma[std::find(ma, ma + 3, i) - ma]);
        std::swap(mb[shared], mb[std::find(mb, mb + 3, j) - mb]);
        ++shared;
      }
  const P a0 = pt(a[ma[0]]), a1 = pt(a[ma[1]]), a2 = pt(a[ma[2]]);
  const P b0 = pt(b[mb[0]]), b1 = pt(b[mb[1]]), b2 = pt(b[mb[2]]);
  switch (shared) {
    case 0:
      return CGAL::do_intersect(T(a0, a1, a2), T(b0, b1, b2));
    case 1:
      // Sharing vertex a0 == b0: they meet elsewhere iff the edge opposite the shared
      // vertex in one triangle meets the other triangle.
      return CGAL::do_intersect(S(a1, a2), T(b0, b1, b2)) ||
             CGAL::do_intersect(S(b1, b2), T(a0, a1, a2));
    case 2:
      // Sharing edge a0a1: they overlap iff coplanar with the third vertices on the
      // same side of the edge.
      return CGAL::coplanar(a0, a1, a2, b2) &&
             CGAL::coplanar_orientation(a0, a1, a2, b2) == CGAL::POSITIVE;
    default:
      return true;  // the same triangle twice
  }
}

}  // namespace slv::algo::offset_detail
