#include "scene/nodes/subdivision.h"

#include <algorithm>

namespace slv::scene {

void SubdivisionNode::rebuild_result(RefreshContext& ctx) {
  algo::SubdivisionOptions o;
  o.scheme = fields_.flag<algo::Scheme>("type", ctx.diags());
  const Slot& subdivisions = fields_.scalar("subdivisions");
  o.levels = std::max(0, subdivisions.as_int());
  // The one level cap, for memory and for the subdivider's own level limit, so that
  // one warning says which limit applied.
  const size_t facets = control().facet_count();
  const algo::LevelCap cap = algo::cap_subdivision_levels(facets, o.levels);
  if (cap.levels < o.levels) {
    if (ctx.diags().once(what() + ":levels:" + std::to_string(o.levels)))
      ctx.diags().warning(subdivisions.source.loc,
                          what() + ": " + std::to_string(o.levels) + " subdivisions " +
                              (cap.by_facets ? "of " + std::to_string(facets) + " facets would exceed " +
                                                   std::to_string(algo::kMaxSubdivisionFacets / 1'000'000) + "M facets"
                                             : "are more than the " + std::to_string(cap.levels) + " slideview makes") +
                              "; using " + std::to_string(cap.levels));
    o.levels = cap.levels;
  }
  o.boundary = fields_.flag<algo::BoundaryInterpolation>("interpolateboundary", ctx.diags());
  sub_.rebuild(control(), o);
  for (const std::string& w : sub_.warnings())
    if (ctx.diags().once(what() + ":" + w)) ctx.diags().warning(loc(), what() + ": " + w);
}

bool SubdivisionNode::update_result(RefreshContext&) {
  sub_.update_positions(control().position);
  return false;
}

}  // namespace slv::scene
