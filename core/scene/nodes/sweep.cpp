#include "scene/nodes/sweep.h"

#include <cmath>

#include "scene/fields.h"
#include "scene/mesh_output.h"
#include "scene/nodes/crosssection.h"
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
  path_points_ = {};
  path_closed_by_repeat_ = false;
  section_ = nullptr;
  if (path_id_.empty()) {
    d.error(loc(), what + ": no path (path CURVE ... endpath)");
  } else if (polyline_point_ids(s, path_id_, &path_points_.ids)) {
    if (path_points_.ids.size() > 2 && path_points_.ids.front() == path_points_.ids.back()) {
      path_points_.ids.pop_back();  // a polyline that returns to its start is a loop
      path_closed_by_repeat_ = true;
    }
    path_points_.resolve(s, what + ", path " + path_id_, loc(), d);
  } else if (Node* n = s.find_node(path_id_); n && (n->keyword() == "bsplinecurve" || n->keyword() == "beziercurve")) {
    if (d.once("sweep-curve-path:" + id()))
      d.warning(loc(), what + ": the path " + path_id_ + " is a " + n->keyword() +
                           ", which is not supported yet (curves are not implemented); the sweep draws nothing");
  } else {
    d.error(loc(), what + ": the path '" + path_id_ + "' is no polyline");
  }
  if (section_id_.empty()) {
    if (!has_section_block_) d.error(loc(), what + ": no crosssection (crosssection ID ... endcrosssection)");
    else d.error(loc(), what + ": the crosssection block names no crosssection");
  } else {
    section_ = static_cast<const CrossSectionNode*>(s.find("crosssection", section_id_));
    if (!section_) d.error(loc(), what + ": unknown crosssection '" + section_id_ + "'");
  }
}

void SweepNode::add_inputs(RefreshContext&, InputSignatures& in) {
  in.topology = mix(in.topology, path_fields_.signature(slf::Role::Topology));
  in.topology = mix(in.topology, section_fields_.signature(slf::Role::Topology));
  in.topology = mix(in.topology, path_points_.identity_sig());
  in.topology = mix(in.topology, reinterpret_cast<uintptr_t>(section_));
  in.geometry = mix(in.geometry, path_fields_.signature(slf::Role::Geometry));
  in.geometry = mix(in.geometry, path_points_.position_sig());
  for (const TransformOp& op : section_ops_)
    for (const Slot& s : op.v) in.geometry = mix(in.geometry, s.version);
  if (section_) {
    in.topology = mix(in.topology, section_->topology_signature());
    in.geometry = mix(in.geometry, section_->geometry_signature());
  }
}

algo::SweepOptions SweepNode::options() const {
  algo::SweepOptions o;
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

bool SweepNode::read_input(RefreshContext&) {
  controls_ = path_points_.positions();
  path_.clear();
  const int slices = fields_.scalar("slices").as_int();
  const bool closed = path_closed_by_repeat_ || path_fields_.scalar("closed").as_bool();
  if (slices >= 2 && controls_.size() >= 2) {
    const size_t segments = closed ? controls_.size() : controls_.size() - 1;
    for (size_t i = 0; i < segments; ++i) {
      const glm::dvec3 a = controls_[i], b = controls_[(i + 1) % controls_.size()];
      for (int k = 0; k < slices; ++k) path_.push_back(a + (b - a) * (double(k) / slices));
    }
    if (!closed) path_.push_back(controls_.back());
  } else {
    path_ = controls_;
  }
  cs_ = section_ ? section_->section() : algo::CrossSection{};
  if (!section_ops_.empty()) {
    const glm::dmat4 m = compose(section_ops_);
    for (glm::dvec2& p : cs_.points) p = glm::dvec2(m * glm::dvec4(p, 0.0, 1.0));
  }
  return closed;
}

void SweepNode::take_result(RefreshContext& ctx, const algo::SweepResult& r, bool topology) {
  report_messages(ctx.diags(), *this, cs_.warnings, {});
  report_messages(ctx.diags(), *this, r.warnings, r.errors);
  const qe::Mesh& m = sweeper_.mesh();
  if (!topology) {
    mesh_.position = m.position;
    return;
  }
  mesh_ = m;
  // The block's surface, else the crosssection's own; unwritten, the sweep's inherited one.
  std::string surface = section_fields_.word("surface");
  if (surface.empty() && section_) surface = section_->surface();
  face_surface_ = -1;
  if (!surface.empty()) {
    face_surface_ = ctx.scene().surface_index(surface);
    if (face_surface_ < 0 && ctx.diags().once("sweep-surface:" + id() + ":" + surface))
      ctx.diags().error(loc(), "sweep " + id() + ": unknown surface '" + surface + "'");
  }
  if (face_surface_ >= 0) mesh_.face_surface.assign(mesh_.face_surface.size(), face_surface_);
  set_extra(stats_, "sweep_samples", double(path_.size()));
  set_extra(stats_, "sweep_closing_error", r.closing_error);
}

void SweepNode::evaluate_topology(RefreshContext& ctx) {
  algo::SweepInput in;
  in.closed_path = read_input(ctx);
  in.path = path_;
  in.set_section(cs_);
  if (path_.empty() || cs_.points.empty()) {  // unresolved: nothing to sweep (reported at resolve)
    sweeper_ = algo::Sweeper();
    mesh_ = qe::Mesh();
    return;
  }
  take_result(ctx, sweeper_.rebuild(in, options()), true);
}

bool SweepNode::evaluate_geometry(RefreshContext& ctx) {
  algo::SweepInput in;
  in.closed_path = read_input(ctx);
  in.path = path_;
  in.set_section(cs_);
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
    const bool closed = path_closed_by_repeat_ || path_fields_.scalar("closed").as_bool();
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
