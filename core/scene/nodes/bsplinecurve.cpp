#include "scene/nodes/bsplinecurve.h"

#include <algorithm>
#include <cmath>

#include "algorithms/curves/curves.h"
#include "scene/mesh_output.h"

namespace slv::scene {

std::vector<glm::dvec3> BSplineCurveNode::default_controls() const {
  return {{-1.5, 0, 0}, {-0.5, 1, 0}, {0.5, 1, 0}, {1.5, 0, 0}};
}

void BSplineCurveNode::sample(RefreshContext& ctx) {
  params_.clear();
  samples_.clear();
  if (controls_.size() < 2) {
    warn(ctx, "needs at least 2 control points; nothing is drawn");
    return;
  }
  std::vector<double> knots;
  for (const Slot& s : fields_.slots("knotlist")) knots.push_back(s.number);
  const double order = fields_.scalar("order").number;
  const int k = std::isfinite(order) ? static_cast<int>(std::lround(std::clamp(order, -1e6, 1e6))) : 4;
  algo::BSplineBuild b = algo::make_bspline(controls_, k, knots, closed());
  report_messages(ctx.diags(), *this, b.warnings, {});
  const int n = slices(ctx, 1000);
  samples_ = algo::sample_bspline(b.curve, n);
  params_ = algo::bspline_sample_parameters(b.curve, n);
}

}  // namespace slv::scene
