#include "scene/nodes/sweep.h"

#include <algorithm>
#include <cmath>

#include "scene/fields.h"
#include "scene/mesh_output.h"
#include "scene/nodes/controlpoint.h"
#include "scene/nodes/crosssection.h"
#include "scene/nodes/curve.h"
#include "scene/scene.h"

namespace slv::scene {

namespace {
const slf::Statement* child_of(const slf::Statement& st, std::string_view kw) {
  const slf::Statement* out = nullptr;
  for (const slf::Statement& c : st.children)
    if (c.keyword == kw) out = &c;  // the last one written wins
  return out;
}

std::string first_word(const slf::Statement& st) {
  if (st.positional.empty() || st.positional[0].elems.empty()) return {};
  return st.positional[0].elems.front().text;
}

FieldValues block_fields(const slf::Statement* block, std::string_view kw, const std::string& what, Diagnostics& d) {
  static const slf::StatementSpec& sweep = *slf::find_statement("sweep");
  slf::Statement empty;
  empty.keyword = std::string(kw);
  return FieldValues(*sweep.child(kw), block ? *block : empty, what, d);
}

TransformOp op_from_field(const slf::Field& f) {
  TransformOp op;
  if (f.name == "translate") op.kind = TransformOp::Kind::Translate;
  else if (f.name == "scale") op.kind = TransformOp::Kind::Scale;
  else op.kind = TransformOp::Kind::Rotate;
  op.v = field_slots(f);
  const size_t want = op.kind == TransformOp::Kind::Rotate ? 4 : 3;
  while (op.v.size() < want) op.v.push_back(make_number_slot(op.kind == TransformOp::Kind::Scale ? 1.0 : 0.0));
  return op;
}
}  // namespace

SweepNode::SweepNode(const slf::Statement& st, Diagnostics& d) : GeometryNode(NodeKind::Sweep, st, d) {
  const std::string what = "sweep " + st.id;
  const slf::Statement* path = child_of(st, "path");
  const slf::Statement* cs = child_of(st, "crosssection");
  if (path) path_id_ = first_word(*path);
  if (cs) section_id_ = first_word(*cs);
  has_section_block_ = cs != nullptr;
  path_fields_ = block_fields(path, "path", what + ", path", d);
  section_fields_ = block_fields(cs, "crosssection", what + ", crosssection", d);
  if (cs)
    if (const slf::Statement* tr = child_of(*cs, "transform"))
      for (const slf::Field& f : tr->fields)
        if (f.name == "translate" || f.name == "scale" || f.name == "rotate") section_ops_.push_back(op_from_field(f));
}

void SweepNode::collect_slots(SlotTable& t) {
  fields_.collect(t);
  path_fields_.collect(t);
  section_fields_.collect(t);
  for (TransformOp& op : section_ops_)
    for (Slot& s : op.v) t.add(&s);
}

void SweepNode::resolve(Scene& s, Diagnostics& d) {
  const std::string what = "sweep " + id();
  path_curve_ = nullptr;
  section_ = nullptr;
  if (path_id_.empty()) {
    d.error(loc(), what + ": no path (path CURVE ... endpath)");
  } else {
    path_curve_ = dynamic_cast<CurveNode*>(s.find_geometry(path_id_));
    if (!path_curve_)
      d.error(loc(), what + ": the path '" + path_id_ + "' is no polyline, bsplinecurve or beziercurve");
  }
  if (section_id_.empty()) {
    if (!has_section_block_) d.error(loc(), what + ": no crosssection (crosssection ID ... endcrosssection)");
    else d.error(loc(), what + ": the crosssection block names no crosssection");
  } else {
    section_ = static_cast<const CrossSectionNode*>(s.find("crosssection", section_id_));
    if (!section_) d.error(loc(), what + ": unknown crosssection '" + section_id_ + "'");
  }
}

void SweepNode::add_inputs(RefreshContext& ctx, InputSignatures& in) {
  in.topology = mix(in.topology, path_fields_.signature(slf::Role::Topology));
  in.topology = mix(in.topology, section_fields_.signature(slf::Role::Topology));
  in.topology = mix(in.topology, reinterpret_cast<uintptr_t>(path_curve_));
  in.topology = mix(in.topology, reinterpret_cast<uintptr_t>(section_));
  in.geometry = mix(in.geometry, path_fields_.signature(slf::Role::Geometry));
  for (const TransformOp& op : section_ops_)
    for (const Slot& s : op.v) in.geometry = mix(in.geometry, s.version);
  if (path_curve_ && ctx.refresh(*path_curve_)) {
    in.topology = mix(in.topology, path_curve_->output().topology_version);
    in.geometry = mix(in.geometry, path_curve_->output().geometry_version);
    // A controlpoint's scale, rotate and crosssection move vertices only: a key that
    // cannot blend falls back to the sweep's section, so the layout stays the sweep's.
    for (const ControlPointNode* c : path_curve_->control_nodes()) {
      if (!c) continue;
      in.geometry = mix(in.geometry, c->attribute_version());
      if (const CrossSectionNode* k = c->crosssection()) {
        if (CurveNode* p = k->profile_curve()) ctx.refresh(*p);
        in.geometry = mix(mix(in.geometry, k->topology_signature()), k->geometry_signature());
      }
    }
  }
  if (section_) {
    if (CurveNode* p = section_->profile_curve()) ctx.refresh(*p);
    in.topology = mix(in.topology, section_->topology_signature());
    in.geometry = mix(in.geometry, section_->geometry_signature());
  }
}

algo::SweepOptions SweepNode::options() const {
  algo::SweepOptions o;
  o.texture = texture_;
  o.minimize_torsion = path_fields_.scalar("minimizetorsion").as_bool();
  o.azimuth = path_fields_.scalar("azimuth").number;
  o.twist = path_fields_.scalar("twist").number;
  o.symmetry = std::max(1, path_fields_.scalar("symmetry").as_int());
  o.begin_cap = section_fields_.scalar("begincap").as_bool();
  o.end_cap = section_fields_.scalar("endcap").as_bool();
  o.mesh_type = fields_.flag<algo::SweepMeshType>("meshtype");
  o.reverse = section_fields_.scalar("orientation").as_bool();
  return o;
}

namespace {
// Splits every segment of per-sample values in n (linear), as the path's samples are.
template <class T>
void split_segments(std::vector<T>& v, int n, bool closed) {
  if (v.size() < 2) return;
  std::vector<T> out;
  const size_t m = v.size(), segments = closed ? m : m - 1;
  out.reserve(segments * size_t(n) + 1);
  for (size_t i = 0; i < segments; ++i) {
    const size_t j = (i + 1) % m;
    for (int k = 0; k < n; ++k) {
      const double w = double(k) / n;
      out.push_back(v[i] * (1 - w) + v[j] * w);
    }
  }
  if (!closed) out.push_back(v.back());
  v = std::move(out);
}
}  // namespace

bool SweepNode::read_input(RefreshContext&) {
  path_.clear();
  controls_.clear();
  ctl_ = SweepControls{};
  if (!path_curve_) return false;
  controls_ = path_curve_->controls();
  std::vector<glm::dvec3> samples = path_curve_->samples();
  std::vector<double> params = path_curve_->sample_parameters();
  if (params.size() != samples.size()) params.clear();
  const double t0 = params.empty() ? 0.0 : params.front();
  const double t1 = params.empty() ? double(samples.size()) - 1 : params.back();
  bool closed = path_curve_->closed() || path_fields_.scalar("closed").as_bool();

  cs_ = section_ ? section_->section() : algo::CrossSection{};
  const glm::dmat4 shape = section_ops_.empty() ? glm::dmat4(1.0) : compose(section_ops_);
  if (!section_ops_.empty())
    for (glm::dvec2& p : cs_.points) p = glm::dvec2(shape * glm::dvec4(p, 0.0, 1.0));

  // A closed curve's controls wrap round (its last blends back into its first).
  ctl_ = sweep_controls(path_curve_->control_nodes(), samples.size(), params, t0, t1, path_curve_->closed(), cs_,
                        shape);
  // Where the key blend stands at the end of the closing segment: the repeated sample's
  // value, else past the last key into the first (u = K).
  double u_close = double(ctl_.keys.size() / std::max<size_t>(cs_.points.size(), 1));
  // A closed curve repeats its first sample at the end (so does a polyline written back
  // to its start): the sweep wants each once.
  if (samples.size() > 2 && samples.front() == samples.back()) {
    samples.pop_back();
    for (auto* v : {&ctl_.scale, &ctl_.tilt})
      if (!v->empty()) v->pop_back();
    if (!ctl_.rotation.empty()) ctl_.rotation.pop_back();
    if (!ctl_.section_at.empty()) {
      u_close = ctl_.section_at.back();
      ctl_.section_at.pop_back();
    }
    closed = true;
  }
  path_closed_ = closed;

  const int slices = fields_.scalar("slices").as_int();
  path_ = std::move(samples);
  if (slices >= 2 && path_.size() >= 2) {
    split_segments(path_, slices, closed);
    split_segments(ctl_.scale, slices, closed);
    split_segments(ctl_.rotation, slices, closed);
    split_segments(ctl_.tilt, slices, closed);
    // u is a position among the keys, not a value: across the closing segment it runs
    // on to u_close (not back down to the first sample's 0).
    if (closed && !ctl_.section_at.empty()) ctl_.section_at.push_back(u_close);
    split_segments(ctl_.section_at, slices, false);
    if (closed && !ctl_.section_at.empty()) ctl_.section_at.pop_back();
  }
  return closed;
}

void SweepNode::take_result(RefreshContext& ctx, const algo::SweepResult& r, bool topology) {
  report_messages(ctx.diags(), *this, cs_.warnings, {});
  report_messages(ctx.diags(), *this, ctl_.warnings, {});
  report_messages(ctx.diags(), *this, r.warnings, r.errors);
  if (!topology) return;  // the sweeper rewrote the positions of its mesh in place
  qe::Mesh& mesh = sweeper_.mesh();
  // The block's surface, else the crosssection's own; unwritten, the sweep's inherited one.
  std::string surface = section_fields_.word("surface");
  if (surface.empty() && section_) surface = section_->surface();
  face_surface_ = -1;
  if (!surface.empty()) {
    face_surface_ = ctx.scene().surface_index(surface);
    if (face_surface_ < 0 && ctx.diags().once("sweep-surface:" + id() + ":" + surface))
      ctx.diags().error(loc(), "sweep " + id() + ": unknown surface '" + surface + "'");
  }
  if (face_surface_ >= 0) mesh.face_surface.assign(mesh.face_surface.size(), face_surface_);
  set_extra(stats_, "sweep_samples", double(path_.size()));
  set_extra(stats_, "sweep_closing_error", r.closing_error);
}

algo::SweepInput SweepNode::input(RefreshContext& ctx) {
  algo::SweepInput in;
  in.closed_path = read_input(ctx);
  in.path = path_;
  in.scale = ctl_.scale;
  in.rotation = ctl_.rotation;
  in.tilt = ctl_.tilt;
  in.set_section(cs_);
  in.section_keys = ctl_.keys;
  in.section_at = ctl_.section_at;
  return in;
}

void SweepNode::evaluate_topology(RefreshContext& ctx) {
  const algo::SweepInput in = input(ctx);
  if (path_.empty() || cs_.points.empty()) {  // unresolved: nothing to sweep (reported at resolve)
    sweeper_ = algo::Sweeper();
    return;
  }
  texture_ = texture_domain(ctx.diags());  // (the `texture` field is a topology input)
  take_result(ctx, sweeper_.rebuild(in, options()), true);
}

bool SweepNode::evaluate_geometry(RefreshContext& ctx) {
  const algo::SweepInput in = input(ctx);
  if (path_.empty() || cs_.points.empty()) {
    evaluate_topology(ctx);
    return true;
  }
  const algo::SweepResult r = sweeper_.update(in, options());
  take_result(ctx, r, r.topology_changed);
  return r.topology_changed;
}

void SweepNode::evaluate_view(RefreshContext&) {
  out_.draw_surface = fields_.scalar("drawsweep").as_bool();
  if (fields_.scalar("drawpath").as_bool() && path_.size() >= 2) {
    Overlay o;
    o.kind = OverlayKind::Other;
    o.lines.color = glm::vec4(0.95f, 0.9f, 0.3f, 1.0f);
    o.lines.width_px = 2.0f;
    const bool closed = path_closed_;
    const size_t n = path_.size(), segments = closed ? n : n - 1;
    for (size_t i = 0; i < segments; ++i) {
      o.lines.points.emplace_back(path_[i]);
      o.lines.points.emplace_back(path_[(i + 1) % n]);
    }
    set_overlay(out_.overlays, std::move(o));
  } else {
    clear_overlay(out_.overlays, OverlayKind::Other);
  }
  if (fields_.scalar("drawcontrols").as_bool()) set_overlay(out_.overlays, sites_overlay(controls_));
  else clear_overlay(out_.overlays, OverlayKind::Sites);
}

}  // namespace slv::scene
