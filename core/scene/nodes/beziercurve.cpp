#include "scene/nodes/beziercurve.h"

#include "algorithms/curves/curves.h"

namespace slv::scene {

void BezierCurveNode::sample(RefreshContext& ctx) {
  params_.clear();
  samples_.clear();
  if (controls_.size() < 2) {
    warn(ctx, "needs at least 2 control points; nothing is drawn");
    return;
  }
  const int n = slices(ctx, 1000);
  if (closed() && controls_.size() == 2)
    warn(ctx, "closed with 2 control points: the curve runs out and back along one line");
  samples_ = algo::sample_bezier(closed() ? algo::close_bezier_controls(controls_) : controls_, n);
  for (int i = 0; i <= n; ++i) params_.push_back(static_cast<double>(i) / n);
}

}  // namespace slv::scene
