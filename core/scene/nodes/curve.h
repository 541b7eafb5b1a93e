// What the three curve kinds share (polyline, bsplinecurve, beziercurve; spec 3.18,
// docs/nodes-curves.md): a list of points or controlpoints resolved by id, the refresh
// inputs (which points: topology; where they are: geometry), the published line set
// (GeometryOutput::lines, drawn in the inherited surface colour), the stats and the
// control overlays. A kind writes only how it samples its controls.
//
// For the sweep: samples() is the curve in its own frame (a closed curve's last sample
// repeats its first), sample_parameters() the curve parameter of each sample, and
// control_nodes() the controlpoints of the list (nullptr for plain points), whose
// scale/rotate/crosssection a sweep reads.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/node.h"

namespace slv::scene {

class PointNode;
class ControlPointNode;

// One entry of a curve's point list: a point, or a controlpoint (and its point).
struct CurvePoint {
  const PointNode* point = nullptr;
  const ControlPointNode* control = nullptr;
  glm::dvec3 position() const;
  uint64_t version() const;
};

class CurveNode : public GeometryNode {
 public:
  void resolve(Scene& s, Diagnostics& d) override;

  const std::vector<glm::dvec3>& samples() const { return samples_; }
  const std::vector<double>& sample_parameters() const { return params_; }
  const std::vector<glm::dvec3>& controls() const { return controls_; }
  std::vector<const ControlPointNode*> control_nodes() const;
  virtual bool closed() const { return false; }

 protected:
  // `list_field`: the declared field naming the points (controlpointlist, pointlist).
  CurveNode(NodeKind kind, const slf::Statement& st, Diagnostics& d, std::string_view list_field);

  void add_inputs(RefreshContext& ctx, InputSignatures& in) override;
  void evaluate_topology(RefreshContext& ctx) override;
  bool evaluate_geometry(RefreshContext& ctx) override;
  void evaluate_view(RefreshContext& ctx) override;
  void publish(bool topology_changed) override;

  // Fills samples_ and params_ from controls_; reports its problems through ctx.
  virtual void sample(RefreshContext& ctx) = 0;
  // The controls when the list is not written (bsplinecurve's four built-in points).
  virtual std::vector<glm::dvec3> default_controls() const { return {}; }
  // What evaluate_view draws: the control polygon and points (drawcontrols), or the
  // points alone (polyline drawpoints).
  virtual bool shows_control_polygon() const { return false; }
  virtual bool shows_points() const { return false; }
  // Warns once: "<kind> <id>: <message>".
  void warn(RefreshContext& ctx, const std::string& message) const;
  // slices read within [1, max], warned about once when outside.
  int slices(RefreshContext& ctx, int max) const;

  std::vector<glm::dvec3> controls_, samples_;
  std::vector<double> params_;

 private:
  void read_controls();

  std::string list_field_;
  std::vector<std::string> ids_;
  std::vector<CurvePoint> points_;
};

}  // namespace slv::scene
