// `polyline id pointlist ( point ... ) [drawpoints f] [closed f] [common fields]
// endpolyline` (spec 3.18): straight segments through the points (points or
// controlpoints), closed back to the first when `closed` is on. Drawn in the surface
// colour; drawpoints shows the points as dots.
#pragma once

#include "scene/nodes/curve.h"

namespace slv::scene {

class PolylineNode : public CurveNode {
 public:
  PolylineNode(const slf::Statement& st, Diagnostics& d) : CurveNode(NodeKind::Polyline, st, d, "pointlist") {}
  bool closed() const override { return fields_.scalar("closed").as_bool(); }

 protected:
  void sample(RefreshContext& ctx) override;
  bool shows_points() const override { return fields_.scalar("drawpoints").as_bool(); }
};

}  // namespace slv::scene
