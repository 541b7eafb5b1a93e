// The only translation unit of slv_geom that includes CGAL: exact signs through the
// filtered predicates of Exact_predicates_inexact_constructions_kernel (interval
// filter, then exact multiprecision), and exact constructions through
// Exact_predicates_exact_constructions_kernel. Reached only when the inline static
// filter of predicates_inline.h cannot decide, so its cost is rarely paid.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "geom/predicates_inline.h"

namespace slv::geom::detail {
namespace {
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

int to_int(CGAL::Sign s) { return s == CGAL::POSITIVE ? 1 : (s == CGAL::NEGATIVE ? -1 : 0); }
Epick::Point_2 p2(const glm::dvec2& p) { return {p.x, p.y}; }
Epick::Point_3 p3(const glm::dvec3& p) { return {p.x, p.y, p.z}; }
}  // namespace

int orient2d_exact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return to_int(CGAL::orientation(p2(a), p2(b), p2(c)));
}

int incircle_exact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                   const glm::dvec2& d) {
  // ON_POSITIVE_SIDE = left of the oriented circle = inside when a, b, c are CCW: the
  // sign of the incircle determinant, as in predicates.h.
  return to_int(CGAL::side_of_oriented_circle(p2(a), p2(b), p2(c), p2(d)));
}

int orient3d_exact(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                   const glm::dvec3& d) {
  // CGAL: POSITIVE when det[b-a, c-a, d-a] > 0, the convention of predicates.h.
  return to_int(CGAL::orientation(p3(a), p3(b), p3(c), p3(d)));
}

glm::dvec2 circumcenter_exact(const glm::dvec2& a, const glm::dvec2& b,
                              const glm::dvec2& c) {
  const Epeck::Point_2 pa(a.x, a.y), pb(b.x, b.y), pc(c.x, c.y);
  if (CGAL::collinear(pa, pb, pc)) {
    // No circle: the circumcentre is at infinity. Same answer as the float formula.
    return circumcenter_float(a, b, c);
  }
  const Epeck::Point_2 cc = CGAL::circumcenter(pa, pb, pc);
  return {CGAL::to_double(cc.x()), CGAL::to_double(cc.y())};
}

}  // namespace slv::geom::detail
