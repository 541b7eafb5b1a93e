#include "scene/nodes/offset.h"

#include <cmath>

namespace slv::scene {

namespace {
double finite(double v) { return std::isfinite(v) ? v : 0.0; }
}  // namespace

void OffsetNode::rebuild_result(RefreshContext& ctx) {
  off_.rebuild(control(), fields_.flag<algo::OffsetType>("type"), finite(fields_.scalar("height").number),
               finite(fields_.scalar("width").number));
  report(ctx);
}

bool OffsetNode::update_result(RefreshContext& ctx) {
  uint64_t before = off_.stats().topology_builds;
  off_.update(control(), finite(fields_.scalar("height").number), finite(fields_.scalar("width").number));
  report(ctx);
  return off_.stats().topology_builds != before;
}

void OffsetNode::report(RefreshContext& ctx) {
  size_t si = off_.stats().self_intersections;
  set_extra(stats_, "self_intersections", si == static_cast<size_t>(-1) ? -1.0 : static_cast<double>(si));
  if (si != static_cast<size_t>(-1) && si > 0 && ctx.diags().once(what() + ":selfx"))
    ctx.diags().warning(loc(), what() + ": the offset surface intersects itself (" + std::to_string(si) +
                                   " facet pairs); offsets are naive (seed)");
}

}  // namespace slv::scene
