#include "algorithms/curves/curves.h"

#include <algorithm>
#include <cmath>

namespace slv::algo {

namespace {

// An order beyond this is a script gone astray, not a curve: de Boor's work and the
// wrapped control list grow with it.
constexpr int kMaxOrder = 32;

glm::dvec3 de_boor_in_span(std::span<const glm::dvec3> P, int k, const std::vector<double>& u, int s, double t) {
  // d[j] = P[j + s - k + 1], j = 0..k-1; k-1 rounds of affine combinations.
  glm::dvec3 d[kMaxOrder];
  for (int j = 0; j < k; ++j) d[j] = P[static_cast<size_t>(j + s - k + 1)];
  for (int r = 1; r < k; ++r)
    for (int j = k - 1; j >= r; --j) {
      const int i = j + s - k + 1;
      const double den = u[static_cast<size_t>(i + k - r)] - u[static_cast<size_t>(i)];
      const double a = den > 0.0 ? (t - u[static_cast<size_t>(i)]) / den : 0.0;
      d[j] = (1.0 - a) * d[j - 1] + a * d[j];
    }
  return d[k - 1];
}

bool nondecreasing(const std::vector<double>& u) {
  for (size_t i = 0; i + 1 < u.size(); ++i)
    if (!(u[i] <= u[i + 1])) return false;  // also false for NaN
  return true;
}

std::string count_text(size_t n) { return std::to_string(n); }

}  // namespace

// ---- Bezier -----------------------------------------------------------------------------

double bernstein(int n, int i, double t) {
  if (i < 0 || i > n) return 0.0;
  double c = 1.0;
  for (int j = 1; j <= i; ++j) c = c * (n - i + j) / j;
  return c * std::pow(t, i) * std::pow(1.0 - t, n - i);
}

glm::dvec3 de_casteljau(std::span<const glm::dvec3> controls, double t) {
  if (controls.empty()) return glm::dvec3(0.0);
  std::vector<glm::dvec3> d(controls.begin(), controls.end());
  for (size_t r = d.size() - 1; r > 0; --r)
    for (size_t i = 0; i < r; ++i) d[i] = (1.0 - t) * d[i] + t * d[i + 1];
  return d[0];
}

std::vector<glm::dvec3> bezier_derivative(std::span<const glm::dvec3> controls) {
  std::vector<glm::dvec3> q;
  if (controls.size() < 2) return {glm::dvec3(0.0)};
  const double n = static_cast<double>(controls.size() - 1);
  for (size_t i = 0; i + 1 < controls.size(); ++i) q.push_back(n * (controls[i + 1] - controls[i]));
  return q;
}

std::vector<glm::dvec3> sample_bezier(const std::vector<glm::dvec3>& controls, int slices) {
  if (controls.empty()) return {};
  slices = std::max(slices, 1);
  std::vector<glm::dvec3> out;
  out.reserve(static_cast<size_t>(slices) + 1);
  for (int i = 0; i <= slices; ++i) out.push_back(de_casteljau(controls, static_cast<double>(i) / slices));
  out.front() = controls.front();  // exact ends
  out.back() = controls.back();
  return out;
}

std::vector<glm::dvec3> close_bezier_controls(std::vector<glm::dvec3> controls) {
  if (controls.size() >= 2 && controls.back() != controls.front()) controls.push_back(controls.front());
  return controls;
}

// ---- B-splines --------------------------------------------------------------------------

std::vector<double> uniform_knots(int count, int order) {
  std::vector<double> u(static_cast<size_t>(std::max(count + order, 0)));
  for (size_t i = 0; i < u.size(); ++i) u[i] = static_cast<double>(i);
  return u;
}

std::vector<double> clamped_knots(int count, int order) {
  std::vector<double> u;
  if (count < 1 || order < 1) return u;
  const int inner = std::max(count - order, 0);  // interior knots
  for (int i = 0; i < order; ++i) u.push_back(0.0);
  for (int i = 1; i <= inner; ++i) u.push_back(static_cast<double>(i));
  for (int i = 0; i < order; ++i) u.push_back(static_cast<double>(inner + 1));
  return u;
}

bool BSpline::valid() const {
  if (order < 1 || controls.size() < static_cast<size_t>(order) || knots.size() != controls.size() + order)
    return false;
  return t_min() < t_max();
}

BSplineBuild make_bspline(const std::vector<glm::dvec3>& P, int order, const std::vector<double>& knots,
                          bool closed) {
  BSplineBuild b;
  BSpline& c = b.curve;
  c.closed = closed;
  const int n = static_cast<int>(P.size());
  if (order < 2) {
    b.warnings.push_back("order " + std::to_string(order) + " is below 2; using 2");
    order = 2;
  }
  if (order > kMaxOrder) {
    b.warnings.push_back("order " + std::to_string(order) + " is above " + std::to_string(kMaxOrder) + "; using " +
                         std::to_string(kMaxOrder));
    order = kMaxOrder;
  }
  if (n < 2) {
    c.order = order;
    return b;
  }
  if (!closed && n < order) {
    b.warnings.push_back("order " + std::to_string(order) + " needs at least " + std::to_string(order) +
                         " control points; with " + std::to_string(n) + " the order is " + std::to_string(n));
    order = n;
  }
  c.order = order;
  const int k = order;
  if (!closed) {
    c.controls = P;
    if (!knots.empty()) {
      if (knots.size() != static_cast<size_t>(n + k))
        b.warnings.push_back("knotlist has " + count_text(knots.size()) + " knots; order " + std::to_string(k) +
                             " with " + std::to_string(n) + " control points takes " + std::to_string(n + k) +
                             "; using uniform knots");
      else if (!nondecreasing(knots))
        b.warnings.push_back("knotlist is not nondecreasing; using uniform knots");
      else if (!(knots[static_cast<size_t>(k - 1)] < knots[static_cast<size_t>(n)]))
        b.warnings.push_back("knotlist leaves the curve an empty domain; using uniform knots");
      else
        c.knots = knots;
    }
    if (c.knots.empty()) c.knots = uniform_knots(n, k);
    return b;
  }
  // Closed: the controls wrapped, P[i mod n] for i < n + k - 1, on periodic knots.
  const int m = n + k - 1;
  c.controls.reserve(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) c.controls.push_back(P[static_cast<size_t>(i % n)]);
  const size_t full = static_cast<size_t>(m + k);
  if (!knots.empty()) {
    if (!nondecreasing(knots)) {
      b.warnings.push_back("knotlist is not nondecreasing; using uniform knots");
    } else if (knots.size() == full) {
      if (knots[static_cast<size_t>(k - 1)] < knots[static_cast<size_t>(m)]) c.knots = knots;
      else b.warnings.push_back("knotlist leaves the curve an empty domain; using uniform knots");
    } else if (knots.size() == static_cast<size_t>(n + 1)) {
      const double T = knots.back() - knots.front();
      if (T > 0.0) {
        // One period u0..un, extended: K[k-1+j] = u[j mod n] + floor(j / n) T.
        c.knots.resize(full);
        for (size_t i = 0; i < full; ++i) {
          const int j = static_cast<int>(i) - (k - 1);
          const int q = j >= 0 ? j / n : -((-j + n - 1) / n);
          c.knots[i] = knots[static_cast<size_t>(j - q * n)] + q * T;
        }
      } else {
        b.warnings.push_back("knotlist leaves the curve an empty domain; using uniform knots");
      }
    } else {
      b.warnings.push_back("knotlist has " + count_text(knots.size()) + " knots; a closed curve of " +
                           std::to_string(n) + " control points takes " + std::to_string(n + 1) +
                           " (one period) or " + std::to_string(full) + "; using uniform knots");
    }
  }
  if (c.knots.empty()) c.knots = uniform_knots(m, k);
  return b;
}

int find_span(const std::vector<double>& u, int k, size_t count, double t) {
  const int lo = k - 1, hi = static_cast<int>(count) - 1;
  if (t >= u[count]) {
    int s = hi;
    while (s > lo && !(u[static_cast<size_t>(s)] < u[static_cast<size_t>(s) + 1])) --s;
    return s;
  }
  t = std::max(t, u[static_cast<size_t>(lo)]);
  auto it = std::upper_bound(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(count), t);
  int s = static_cast<int>(it - u.begin()) - 1;
  return std::clamp(s, lo, hi);
}

glm::dvec3 de_boor(std::span<const glm::dvec3> controls, int order, const std::vector<double>& knots, double t) {
  const size_t n = controls.size();
  if (order < 1 || order > kMaxOrder || n < static_cast<size_t>(order) || knots.size() != n + order)
    return n ? controls[0] : glm::dvec3(0.0);
  t = std::clamp(t, knots[static_cast<size_t>(order) - 1], knots[n]);
  return de_boor_in_span(controls, order, knots, find_span(knots, order, n, t), t);
}

BSpline bspline_derivative(const BSpline& c) {
  BSpline d;
  d.closed = c.closed;
  const int k = c.order;
  const size_t m = c.controls.size();
  if (k <= 1 || m < 2) {
    d.order = std::max(k, 1);
    d.controls.assign(m, glm::dvec3(0.0));
    d.knots = c.knots;
    return d;
  }
  d.order = k - 1;
  for (size_t i = 0; i + 1 < m; ++i) {
    const double den = c.knots[i + static_cast<size_t>(k)] - c.knots[i + 1];
    d.controls.push_back(den > 0.0 ? (k - 1) / den * (c.controls[i + 1] - c.controls[i]) : glm::dvec3(0.0));
  }
  d.knots.assign(c.knots.begin() + 1, c.knots.end() - 1);
  return d;
}

std::vector<double> bspline_sample_parameters(const BSpline& c, int slices) {
  std::vector<double> ts;
  if (!c.valid()) return ts;
  slices = std::max(slices, 1);
  const double t0 = c.t_min(), t1 = c.t_max();
  ts.reserve(static_cast<size_t>(slices) + 1);
  for (int i = 0; i < slices; ++i) ts.push_back(t0 + (t1 - t0) * i / slices);
  ts.push_back(t1);
  return ts;
}

std::vector<glm::dvec3> sample_bspline(const BSpline& c, int slices) {
  std::vector<glm::dvec3> out;
  for (double t : bspline_sample_parameters(c, slices)) out.push_back(de_boor(c, t));
  if (c.closed && !out.empty()) out.back() = out.front();
  return out;
}

std::vector<glm::dvec3> sample_bspline(const std::vector<glm::dvec3>& controls, int order,
                                       const std::vector<double>& knots, bool closed, int slices) {
  return sample_bspline(make_bspline(controls, order, knots, closed).curve, slices);
}

}  // namespace slv::algo
