// The out-of-line entry points of predicates.h: dispatch on the accuracy to the
// inline forms (the exact fallbacks are in predicates_cgal.cpp).
#include "geom/predicates.h"

#include "geom/predicates_inline.h"

namespace slv::geom {

int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, Accuracy acc) {
  if (acc == Accuracy::FloatNaive) return orient2d_t<Accuracy::FloatNaive>(a, b, c);
  return orient2d_t<Accuracy::Float>(a, b, c);
}

int incircle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
             const glm::dvec2& d, Accuracy acc) {
  if (acc == Accuracy::FloatNaive) return incircle_t<Accuracy::FloatNaive>(a, b, c, d);
  return incircle_t<Accuracy::Float>(a, b, c, d);
}

int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
             const glm::dvec3& d, Accuracy acc) {
  if (acc == Accuracy::FloatNaive) return orient3d_t<Accuracy::FloatNaive>(a, b, c, d);
  return orient3d_t<Accuracy::Float>(a, b, c, d);
}

glm::dvec2 circumcenter(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                        Accuracy acc) {
  if (acc == Accuracy::Exact) return detail::circumcenter_exact(a, b, c);
  return circumcenter_float(a, b, c);
}

}  // namespace slv::geom
