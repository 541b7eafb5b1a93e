// `bsplinecurve id [order k] [knotlist ( k0 ... )] controlpointlist ( point ... )
// [closed f] [slices n] [drawcontrols f] [common fields] endbsplinecurve` (spec 3.18):
// the B-spline of order k (default 4, cubic) of its control points (points or
// controlpoints), sampled with `slices` segments over the whole curve (1..1000,
// default 5) by de Boor (algorithms/curves). Without a knotlist the knots are uniform 0, 1, 2, ...
// (the spec's default; the curve starts near, not at, its first point); closed curves
// are periodic. Without a controlpointlist: the spec's four built-in points.
#pragma once

#include "scene/nodes/curve.h"

namespace slv::scene {

class BSplineCurveNode : public CurveNode {
 public:
  BSplineCurveNode(const slf::Statement& st, Diagnostics& d)
      : CurveNode(NodeKind::BSplineCurve, st, d, "controlpointlist") {}
  bool closed() const override { return fields_.scalar("closed").as_bool(); }

 protected:
  void sample(RefreshContext& ctx) override;
  std::vector<glm::dvec3> default_controls() const override;
  bool shows_control_polygon() const override { return fields_.scalar("drawcontrols").as_bool(); }
};

}  // namespace slv::scene
