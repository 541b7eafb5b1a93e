// The node base: fields from the declaration, and the one refresh skeleton.
#include <cassert>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "quadedge/checks.h"
#include "scene/fields.h"
#include "scene/mesh_output.h"
#include "scene/node.h"
#include "scene/scene.h"
#include "slf/schema.h"

namespace slv::scene {

namespace {
const slf::StatementSpec& declaration_of(const slf::Statement& st) {
  const slf::StatementSpec* spec = slf::find_statement(st.keyword);
  if (!spec) throw std::logic_error("'" + st.keyword + "' has no declaration (slf/schema.cpp)");
  return *spec;
}
std::string what_of(const slf::Statement& st) { return st.id.empty() ? st.keyword : st.keyword + " " + st.id; }
// The common attributes, or their defaults for kinds that do not declare them (the
// parsed-but-unsupported fog, crosssection, controlpoint).
const Slot& common_slot(const FieldValues& f, std::string_view name) {
  static const Slot solid = make_number_slot(0), surface = [] {
    Slot s;
    s.source.kind = slf::Scalar::Kind::Word;
    return s;
  }(), shading = make_number_slot(0), lod = make_number_slot(3);
  if (f.declares(name)) return f.scalar(name);
  return name == "solid" ? solid : name == "surface" ? surface : name == "shading" ? shading : lod;
}
}  // namespace

Node::Node(NodeKind kind, const slf::Statement& st, Diagnostics& d)
    : fields_(declaration_of(st), st, what_of(st), d), kind_(kind), keyword_(st.keyword), id_(st.id), loc_(st.loc) {}

GeometryNode::GeometryNode(NodeKind kind, const slf::Statement& st, Diagnostics& d)
    : Node(kind, st, d),
      common{common_slot(fields_, "solid"), common_slot(fields_, "surface"), common_slot(fields_, "shading"),
             common_slot(fields_, "lod")},
      publisher_(std::make_unique<MeshPublisher>()) {}

GeometryNode::~GeometryNode() = default;

void GeometryNode::publish(bool topology_changed) {
  static const qe::Mesh empty;
  const qe::Mesh* m = mesh();
  publisher_->publish(m ? *m : empty, out_, stats_, topology_changed);
}

void GeometryNode::refresh(RefreshContext& ctx) {
  InputSignatures in{fields_.signature(slf::Role::Topology), fields_.signature(slf::Role::Geometry),
                     fields_.signature(slf::Role::View)};
  add_inputs(ctx, in);
  const bool changed = !evaluated_ || in.topology != last_.topology || in.geometry != last_.geometry ||
                       in.view != last_.view;
  if (!changed) return;
  // After a cancelled evaluation the node's working state (its mesh, caches) is half
  // made: the next change of any input rebuilds it whole.
  const bool topology = !evaluated_ || rebuild_next_ || in.topology != last_.topology;
  const bool geometry = !topology && in.geometry != last_.geometry;
  const auto t0 = std::chrono::steady_clock::now();
  // The inputs count as seen even if the evaluation is cancelled, so that it is not
  // restarted every frame: the previous output stays until an input changes again.
  last_ = in;
  evaluated_ = true;
  progress::Subject subject(keyword(), id());
  try {
    if (topology || geometry) {
      bool topology_changed = true;
      if (topology) evaluate_topology(ctx);
      else topology_changed = evaluate_geometry(ctx);
      rebuild_next_ = false;
      ++(topology_changed ? stats_.topology_builds : stats_.geometry_updates);
      publish(topology_changed);
#ifndef NDEBUG
      // The kernel's invariants after every evaluation (debug builds): a node that
      // corrupts its mesh is caught where it did, not where the mesh is next read.
      if (const qe::Mesh* m = mesh()) {
        std::vector<std::string> problems = qe::check_mesh(*m, 3);
        if (!problems.empty()) throw std::logic_error(keyword() + " " + id() + ": " + problems.front());
      }
#endif
    }
    evaluate_view(ctx);
  } catch (progress::Cancelled& c) {
    rebuild_next_ = true;
    if (!c.reported) {
      c.reported = true;
      ctx.diags().warning(loc(), cancelled_message(c.where));
    }
    throw;
  }
  stats_.eval_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string GeometryNode::cancelled_message(const progress::Report& r) const {
  char how_far[96] = "";
  if (r.fraction >= 0) std::snprintf(how_far, sizeof how_far, " at %.0f%%", 100.0 * r.fraction);
  char after[64];
  std::snprintf(after, sizeof after, " after %.1f s", r.seconds);
  std::string msg = keyword() + " " + id() + ": evaluation cancelled";
  if (!r.stage.empty()) msg += " in " + r.stage + how_far;
  msg += after;
  msg += "; the previous result stays until one of its inputs changes";
  return msg;
}

bool RefreshContext::refresh(GeometryNode& node) {
  if (node.refreshed_frame == frame_) return true;
  if (node.refreshing) {
    report_cycle(node);
    return false;
  }
  if (depth_ >= kMaxInstanceDepth) {
    report_too_deep(node);
    return false;
  }
  // Restored also when a cancelled evaluation (util/progress.h) unwinds through here.
  struct Entered {
    GeometryNode& n;
    int& depth;
    Entered(GeometryNode& node, int& d) : n(node), depth(d) {
      n.refreshing = true;
      ++depth;
    }
    ~Entered() {
      --depth;
      n.refreshing = false;
    }
  } entered(node, depth_);
  node.refresh(*this);
  node.refreshed_frame = frame_;
  return true;
}

void RefreshContext::report_too_deep(const Node& node) {
  if (diags_.once("instance-depth"))  // one chain that deep makes many such cuts: say it once
    diags_.error(node.loc(), node.keyword() + " " + node.id() + ": instanced more than " +
                                 std::to_string(kMaxInstanceDepth) +
                                 " levels deep (instances of instances ...); it is left out there");
}

void RefreshContext::report_cycle(const Node& node) {
  if (diags_.once("cycle:" + node.id()))
    diags_.error(node.loc(), node.keyword() + " " + node.id() +
                                 ": instances itself (a cycle in the scene graph); "
                                 "the cycle is cut here");
}

geom::TextureDomain GeometryNode::texture_domain(Diagnostics& d) const {
  const std::vector<std::span<const Slot>> corners = fields_.arguments("texture");
  std::vector<glm::dvec3> c;
  for (std::span<const Slot> k : corners) c.push_back(texture_coordinate(k));
  switch (c.size()) {
    case 0: return {};
    case 2: return geom::TextureDomain::rectangle(c[0], c[1]);
    case 3: return {c[0], c[1], c[2], c[0] + c[2] - c[1]};
    case 4: return {c[0], c[1], c[2], c[3]};
    default:
      if (d.once(id() + ":texture-corners"))
        d.warning(loc(), keyword() + " " + id() + ": texture gives " + std::to_string(c.size()) +
                             " coordinate; expected 2 (A C) or 4 (A B C D); using the unit square");
      return {};
  }
}

}  // namespace slv::scene
