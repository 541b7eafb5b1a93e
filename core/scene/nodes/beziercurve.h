// `beziercurve id controlpointlist ( point ... ) [slices n] [closed f] [drawcontrols f]
// [common fields] endbeziercurve` (spec 3.18): the Bezier curve of degree (count - 1) of
// its control points (points or controlpoints), sampled with `slices` segments over the
// whole curve (1..1000, default 5) by de Casteljau (algorithms/curves). `closed` (an
// addition: the spec lists no such field) closes the control polygon back to the first
// point: the curve of degree count returns to P0 (algo::close_bezier_controls).
#pragma once

#include "scene/nodes/curve.h"

namespace slv::scene {

class BezierCurveNode : public CurveNode {
 public:
  BezierCurveNode(const slf::Statement& st, Diagnostics& d)
      : CurveNode(NodeKind::BezierCurve, st, d, "controlpointlist") {}
  bool closed() const override { return fields_.scalar("closed").as_bool(); }

 protected:
  void sample(RefreshContext& ctx) override;
  bool shows_control_polygon() const override { return fields_.scalar("drawcontrols").as_bool(); }
};

}  // namespace slv::scene
