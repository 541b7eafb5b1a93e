// Curve evaluation for the curve nodes (polyline, bsplinecurve, beziercurve) and for
// the sweep's path: de Casteljau and de Boor point evaluation, derivatives (as curves
// of one order less), uniform/clamped/periodic knot vectors and sampling. No scene
// includes; plain glm::dvec3 control points.
//
// Sampling (docs/nodes-curves.md): `slices` segments over the whole curve, evenly in
// its parameter: t = i / slices for a Bezier curve, t_min + (t_max - t_min) i / slices
// over a B-spline's domain [knots[order-1], knots[count]] (the corpus writes
// `slices {expr 15*$bez_slices}` for a B-spline of 15 spans, to match 15 Bezier
// segments of bez_slices each). A closed curve's last sample repeats its first exactly,
// so consecutive samples are the segments to draw (a sweep that wants each point once
// drops the last).
//
// Knots when none are given (spec 3.18: default knotlist (0 1 2 ...)): uniform,
// unclamped, 0, 1, ..., count + order - 1. The curve then starts near, not at, its first
// control point (the corpus's rim curves add a phantom point p_ before p0 so that the
// cubic starts at p0). A closed curve wraps its first order-1 controls after the last
// ones on periodic knots, so it closes with C^(order-2) continuity.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace slv::algo {

// ---- Bezier ---------------------------------------------------------------------------
// The Bernstein polynomial B_{i,n}(t) = C(n,i) t^i (1-t)^(n-i).
double bernstein(int n, int i, double t);
// The point at t in [0,1] of the Bezier curve of degree controls.size()-1 (de Casteljau).
// An empty list gives (0,0,0).
glm::dvec3 de_casteljau(std::span<const glm::dvec3> controls, double t);
// The controls of the derivative curve (degree one less): n (P[i+1] - P[i]).
std::vector<glm::dvec3> bezier_derivative(std::span<const glm::dvec3> controls);
// slices + 1 points at t = i / slices (slices < 1 reads as 1); empty for no controls.
std::vector<glm::dvec3> sample_bezier(const std::vector<glm::dvec3>& controls, int slices);
// The control polygon of a closed Bezier curve (beziercurve closed): the first control
// appended after the last, so the curve (one degree more) returns to P0; unchanged when
// the last already equals the first. The loop is C^0 at P0, and C^1 exactly when P0 is
// the midpoint of P1 and the last control (the end tangents are (n+1)(P1 - P0) and
// (n+1)(P0 - Pn)).
std::vector<glm::dvec3> close_bezier_controls(std::vector<glm::dvec3> controls);

// ---- B-splines ------------------------------------------------------------------------
// 0, 1, ..., count + order - 1 (uniform, unclamped).
std::vector<double> uniform_knots(int count, int order);
// Clamped (open uniform): order-fold 0 and count-order+1 at the ends, 1, 2, ... inside;
// the curve interpolates its first and last control points.
std::vector<double> clamped_knots(int count, int order);

// A B-spline ready for de Boor: for a closed curve the controls are already wrapped
// (count + order - 1 of them) and the knots periodic.
struct BSpline {
  std::vector<glm::dvec3> controls;
  std::vector<double> knots;  // controls.size() + order values, nondecreasing
  int order = 4;
  bool closed = false;
  double t_min() const { return knots[static_cast<size_t>(order) - 1]; }
  double t_max() const { return knots[controls.size()]; }
  bool valid() const;  // order >= 1, enough knots, t_min < t_max
};

struct BSplineBuild {
  BSpline curve;
  std::vector<std::string> warnings;  // what was replaced by a default, and why
};

// Builds the curve from `count` control points, an order and knots:
//  * order < 2 reads as 2; an open curve of fewer points than its order gets the order
//    of its point count (warned);
//  * knots empty: the default above. An open curve takes count + order knots; a closed
//    one either count + 1 knots (one period, extended periodically) or the full
//    count + 2 order - 1 of the wrapped controls. Knots that are not nondecreasing, of
//    another count, or with an empty domain are warned about and replaced by the default.
// Fewer than 2 controls give an invalid curve (no warning: the node says why).
BSplineBuild make_bspline(const std::vector<glm::dvec3>& controls, int order, const std::vector<double>& knots,
                          bool closed);

// The knot span s with knots[s] <= t < knots[s+1] within the domain (the last
// non-empty span for t >= t_max, the first for t <= t_min).
int find_span(const std::vector<double>& knots, int order, size_t count, double t);
// The point at t of the B-spline of this order over these knots (de Boor); t is clamped
// to the domain [knots[order-1], knots[controls.size()]]. Needs controls.size() >= order
// and controls.size() + order knots.
glm::dvec3 de_boor(std::span<const glm::dvec3> controls, int order, const std::vector<double>& knots, double t);
inline glm::dvec3 de_boor(const BSpline& c, double t) { return de_boor(c.controls, c.order, c.knots, t); }
// The derivative as a B-spline of order - 1 on the same domain (order 1 stays order 1
// with zero controls).
BSpline bspline_derivative(const BSpline& c);

// The parameters sampled: `slices` even segments of the domain (slices < 1 reads as
// 1); the first is t_min, the last t_max.
std::vector<double> bspline_sample_parameters(const BSpline& c, int slices);
// The curve at those parameters; a closed curve's last point is set to its first.
std::vector<glm::dvec3> sample_bspline(const BSpline& c, int slices);
// The same from raw inputs (make_bspline, warnings dropped); empty when invalid.
std::vector<glm::dvec3> sample_bspline(const std::vector<glm::dvec3>& controls, int order,
                                       const std::vector<double>& knots /*empty: uniform*/, bool closed,
                                       int slices);

}  // namespace slv::algo
