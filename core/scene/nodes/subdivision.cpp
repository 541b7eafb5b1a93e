#include "scene/nodes/subdivision.h"

namespace slv::scene {

void SubdivisionNode::rebuild_result(RefreshContext& ctx) {
  algo::SubdivisionOptions o;
  o.scheme = fields_.flag<algo::Scheme>("type");
  // Negative levels and levels past the caps are warned about by the subdivider.
  o.levels = fields_.scalar("subdivisions").as_int();
  o.boundary = fields_.flag<algo::BoundaryInterpolation>("interpolateboundary");
  sub_.rebuild(control(), o);
  for (const std::string& w : sub_.warnings())
    if (ctx.diags().once(what() + ":" + w)) ctx.diags().warning(loc(), what() + ": " + w);
}

bool SubdivisionNode::update_result(RefreshContext&) {
  sub_.update_positions(control().position);
  return false;
}

}  // namespace slv::scene
