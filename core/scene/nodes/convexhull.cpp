#include "scene/nodes/convexhull.h"

#include "algorithms/hull/hull.h"
#include "scene/fields.h"
#include "scene/mesh_output.h"

namespace slv::scene {

ConvexHullNode::ConvexHullNode(const slf::Statement& st, Diagnostics& d) : GeometryNode(NodeKind::ConvexHull, st, d) {
  if (!st.positional.empty()) points_.ids = list_words(st.positional[0]);
}

void ConvexHullNode::resolve(Scene& s, Diagnostics& d) { points_.resolve(s, "convexhull " + id(), loc(), d); }

void ConvexHullNode::add_inputs(RefreshContext&, InputSignatures& in) {
  in.topology = mix(in.topology, points_.identity_sig());
  in.geometry = mix(in.geometry, points_.position_sig());
}

void ConvexHullNode::evaluate_topology(RefreshContext& ctx) {
  algo::HullResult r =
      algo::convex_hull(points_.positions(), fields_.flag<geom::Accuracy>("accuracy"), mesh_);
  report_messages(ctx.diags(), *this, r.warnings, r.errors);
  set_extra(stats_, "hull_recomputes", static_cast<double>(++recomputes_));
}

}  // namespace slv::scene
