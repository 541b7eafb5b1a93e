#include "scene/nodes/polyline.h"

namespace slv::scene {

void PolylineNode::sample(RefreshContext& ctx) {
  samples_.clear();
  params_.clear();
  if (controls_.size() < 2) {
    warn(ctx, "needs at least 2 points; nothing is drawn");
    return;
  }
  samples_ = controls_;
  if (closed() && controls_.size() > 2) samples_.push_back(controls_.front());
  for (size_t i = 0; i < samples_.size(); ++i) params_.push_back(static_cast<double>(i));
}

}  // namespace slv::scene
