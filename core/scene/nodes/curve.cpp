#include "scene/nodes/curve.h"

#include <algorithm>

#include "scene/mesh_output.h"
#include "scene/nodes/controlpoint.h"
#include "scene/nodes/point.h"
#include "scene/scene.h"

namespace slv::scene {

namespace {
constexpr float kCurveWidthPx = 2.0f;
const glm::vec4 kControlColor(1.0f, 0.9f, 0.1f, 1.0f);  // the control meshes' yellow
}  // namespace

glm::dvec3 CurvePoint::position() const {
  if (control) return control->position();
  return point ? point->position() : glm::dvec3(0.0);
}

uint64_t CurvePoint::version() const {
  if (control) return control->position_version();
  return point ? point->version() : 0;
}

CurveNode::CurveNode(NodeKind kind, const slf::Statement& st, Diagnostics& d, std::string_view list_field)
    : GeometryNode(kind, st, d), list_field_(list_field) {
  for (const Slot& s : fields_.slots(list_field)) ids_.push_back(s.source.text);
}

void CurveNode::resolve(Scene& s, Diagnostics& d) {
  points_.clear();
  for (const std::string& id : ids_) {
    CurvePoint p;
    if ((p.point = s.find_point(id))) {
      points_.push_back(p);
    } else if (Node* n = s.find("controlpoint", id)) {
      p.control = static_cast<const ControlPointNode*>(n);
      points_.push_back(p);
    } else {
      d.error_once(loc(), keyword() + " " + this->id() + ": unknown point or controlpoint '" + id + "'");
    }
  }
}

std::vector<const ControlPointNode*> CurveNode::control_nodes() const {
  std::vector<const ControlPointNode*> out;
  for (const CurvePoint& p : points_) out.push_back(p.control);
  return out;
}

void CurveNode::add_inputs(RefreshContext&, InputSignatures& in) {
  uint64_t which = 31, where = 37;
  for (const CurvePoint& p : points_) {
    which = mix(which, reinterpret_cast<uintptr_t>(p.control));
    which = mix(which, reinterpret_cast<uintptr_t>(p.control ? p.control->point() : p.point));
    where = mix(where, p.version());
  }
  in.topology = mix(in.topology, mix(which, points_.size()));
  in.geometry = mix(in.geometry, where);
}

void CurveNode::read_controls() {
  controls_.clear();
  if (points_.empty() && !fields_.written(list_field_)) {
    controls_ = default_controls();
    return;
  }
  for (const CurvePoint& p : points_) controls_.push_back(p.position());
}

void CurveNode::evaluate_topology(RefreshContext& ctx) {
  read_controls();
  sample(ctx);
}

bool CurveNode::evaluate_geometry(RefreshContext& ctx) {
  // Every sample count follows from topology inputs (counts, order, knots, slices,
  // closed), so moved points move the samples only.
  const size_t before = samples_.size();
  read_controls();
  sample(ctx);
  return samples_.size() != before;
}

void CurveNode::evaluate_view(RefreshContext&) {
  const bool polygon = shows_control_polygon(), points = polygon || shows_points();
  if (!points || controls_.empty()) {
    clear_overlay(out_.overlays, OverlayKind::ControlMesh);
    clear_overlay(out_.overlays, OverlayKind::Sites);
    return;
  }
  if (polygon) {
    Overlay o;
    o.kind = OverlayKind::ControlMesh;
    o.lines.color = kControlColor;
    o.lines.width_px = 1.5f;
    const size_t n = controls_.size();
    const size_t segments = closed() && n > 2 ? n : n - 1;
    for (size_t i = 0; i < segments; ++i) {
      o.lines.points.push_back(glm::vec3(controls_[i]));
      o.lines.points.push_back(glm::vec3(controls_[(i + 1) % n]));
    }
    o.points.color = kControlColor;
    o.points.size_px = 6.0f;
    for (const glm::dvec3& p : controls_) o.points.points.push_back(glm::vec3(p));
    set_overlay(out_.overlays, std::move(o));
    clear_overlay(out_.overlays, OverlayKind::Sites);
  } else {
    set_overlay(out_.overlays, sites_overlay(controls_));
    clear_overlay(out_.overlays, OverlayKind::ControlMesh);
  }
}

void CurveNode::publish(bool topology_changed) {
  LineSet& l = out_.lines;
  l.points.clear();
  l.width_px = kCurveWidthPx;
  for (size_t i = 0; i + 1 < samples_.size(); ++i) {
    l.points.push_back(glm::vec3(samples_[i]));
    l.points.push_back(glm::vec3(samples_[i + 1]));
  }
  if (topology_changed) ++out_.topology_version;
  ++out_.geometry_version;
  stats_.vertices = samples_.size();
  stats_.edges = l.points.size() / 2;
  stats_.facets = 0;
  stats_.boundary_edges = 0;
  stats_.genus = -1;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& p : samples_) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (samples_.empty()) lo = hi = glm::dvec3(0.0);
  stats_.bbox_min = lo;
  stats_.bbox_max = hi;
}

void CurveNode::warn(RefreshContext& ctx, const std::string& message) const {
  report_messages(ctx.diags(), *this, {message}, {});
}

int CurveNode::slices(RefreshContext& ctx, int max) const {
  const Slot& s = fields_.scalar("slices");
  const int v = s.as_int();
  if (v >= 1 && v <= max) return v;
  const int used = std::clamp(v, 1, max);
  const std::string m = "slices " + std::to_string(v) + " is outside 1.." + std::to_string(max) + "; using " + std::to_string(used);
  if (ctx.diags().once(keyword() + " " + id() + ":" + m)) ctx.diags().warning(s.source.loc, keyword() + " " + id() + ": " + m);
  return used;
}

}  // namespace slv::scene
