// Geometric predicates in the three accuracies of the language (spec 11.2). Every
// decision an algorithm makes (which side, inside the circle) goes through here.
//
//   FloatNaive  plain double arithmetic; no guarantee (teaching, speed comparison)
//   Float       filtered exact predicates: a fast floating-point filter, and an exact
//               fallback when the filter cannot decide, so every sign is correct
//   Exact       as Float, and constructions (circumcentres, intersections) are computed
//               exactly before rounding
//
// The exact fallbacks live in one dedicated translation unit (CGAL's filtered kernels),
// so nothing else in core/ includes CGAL headers.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace slv::geom {

enum class Accuracy : int { FloatNaive = 0, Float = 1, Exact = 2 };  // SLF_ values

// > 0 if a, b, c turn counter-clockwise, < 0 clockwise, 0 collinear. Returns -1, 0, 1.
int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
             Accuracy acc = Accuracy::Float);

// > 0 if d is strictly inside the circle through a, b, c (given counter-clockwise),
// < 0 outside, 0 on it.
int incircle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
             const glm::dvec2& d, Accuracy acc = Accuracy::Float);

// > 0 if d lies on the positive side of the plane through a, b, c, i.e. a, b, c
// appear counter-clockwise seen from d; < 0 on the other side; 0 coplanar.
int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
             const glm::dvec3& d, Accuracy acc = Accuracy::Float);

// Constructions. Under Exact they are computed exactly and rounded once.
glm::dvec2 circumcenter(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                        Accuracy acc = Accuracy::Float);

}  // namespace slv::geom
