// `beziercurve id controlpointlist ( point ... ) [slices n] [drawcontrols f] [common
// fields] endbeziercurve` (spec 3.18): the Bezier curve of degree (count - 1) of its
// control points (points or controlpoints), sampled with `slices` segments over the
// whole curve (1..1000, default 5) by de Casteljau (algorithms/curves).
#pragma once

#include "scene/nodes/curve.h"

namespace slv::scene {

class BezierCurveNode : public CurveNode {
 public:
  BezierCurveNode(const slf::Statement& st, Diagnostics& d)
      : CurveNode(NodeKind::BezierCurve, st, d, "controlpointlist") {}

 protected:
  void sample(RefreshContext& ctx) override;
  bool shows_control_polygon() const override { return fields_.scalar("drawcontrols").as_bool(); }
};

}  // namespace slv::scene
