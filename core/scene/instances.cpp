#include "scene/instances.h"

#include <algorithm>

#include <glm/matrix.hpp>

#include "scene/fields.h"
#include "scene/nodes/group.h"
#include "scene/scene.h"

namespace slv::scene {

uint64_t Instance::transform_version() const {
  uint64_t h = 7;
  for (const TransformOp& op : ops)
    for (const Slot& s : op.v) h = mix(h, s.version);
  return h;
}

static TransformOp op_from_field(const slf::Field& f) {
  TransformOp op;
  if (f.name == "translate") op.kind = TransformOp::Kind::Translate;
  else if (f.name == "scale") op.kind = TransformOp::Kind::Scale;
  else op.kind = TransformOp::Kind::Rotate;
  op.v = field_slots(f);
  size_t want = op.kind == TransformOp::Kind::Rotate ? 4 : 3;
  while (op.v.size() < want) op.v.push_back(make_number_slot(0.0));
  return op;
}

static TransformOp op_from_lookat(const slf::StatementSpec& spec, const slf::Statement& st, Diagnostics& d) {
  TransformOp op;
  op.kind = TransformOp::Kind::LookAt;
  FieldValues f(spec, st, "lookat", d);  // eye, target, up with their declared defaults
  for (const char* name : {"eye", "target", "up"})
    for (const Slot& s : f.slots(name)) op.v.push_back(s);
  while (op.v.size() < 9) op.v.push_back(make_number_slot(0.0));
  return op;
}

Instance read_instance(const slf::Statement& st, const std::string& owner, Diagnostics& d) {
  static const slf::StatementSpec& spec = *slf::find_statement("instance");
  Instance in;
  in.loc = st.loc;
  if (!st.positional.empty() && !st.positional[0].elems.empty())
    in.target_id = st.positional[0].elems.front().text;
  else
    in.target_id = st.id;
  in.fields = FieldValues(spec, st, owner + ", instance " + in.target_id, d);
  in.attr_index[0] = in.fields.index_of("surface");
  in.attr_index[1] = in.fields.index_of("shading");
  in.attr_index[2] = in.fields.index_of("lod");
  in.id = in.fields.word("id");
  if (in.id.empty()) in.id = in.target_id;
  // Transforms (fields) and lookat blocks (children) in written order.
  struct Item { int seq; TransformOp op; };
  std::vector<Item> items;
  for (const slf::Field& f : st.fields)
    if (f.name == "translate" || f.name == "rotate" || f.name == "scale")
      items.push_back({f.seq, op_from_field(f)});
  for (const slf::Statement& c : st.children)
    if (c.keyword == "lookat") items.push_back({c.seq, op_from_lookat(*spec.child("lookat"), c, d)});
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.seq < b.seq; });
  for (Item& it : items) in.ops.push_back(std::move(it.op));
  return in;
}

void InstanceList::read_children(const slf::Statement& st, const std::string& owner, Diagnostics& d) {
  for (const slf::Statement& c : st.children)
    if (c.keyword == "instance") items.push_back(read_instance(c, owner, d));
}

void InstanceList::collect_slots(SlotTable& t) {
  for (Instance& in : items) {
    in.fields.collect(t);
    for (TransformOp& op : in.ops)
      for (Slot& s : op.v) t.add(&s);
  }
}

void InstanceList::resolve(Scene& s, const std::string& owner, Diagnostics& d) {
  for (Instance& in : items) {
    in.target = s.find_node(in.target_id);
    if (!in.target)
      d.error_once(in.loc, owner + ": instance of unknown node '" + in.target_id + "'");
  }
}

const Instance* InstanceList::find(const std::string& instance_id) const {
  for (const Instance& in : items)
    if (in.id == instance_id) return &in;
  return nullptr;
}

// The surface below an explicit `surface` slot (spec 11.5: the innermost explicit value
// wins, SLF_INHERIT and an empty slot defer upward), as the frame builder resolves it.
// Its version is part of the topology signature: the merged facets carry the surface.
static int inner_surface(RefreshContext& ctx, const Slot& slot, int outer, uint64_t& tsig) {
  tsig = mix(tsig, slot.version);
  if (slot.text.empty()) return outer;
  const int idx = ctx.scene().surface_index(slot.text);
  return idx >= 0 ? idx : outer;
}

// `groups` is the chain of groups being walked into: a group met again on it instances
// itself, and is cut there (walking on would repeat the chain 64 levels deep, and
// exponentially often when a group instances itself twice). `surface` is the one the
// instances above give (-1: none), which the pieces' own facets may still override.
static void gather(RefreshContext& ctx, const InstanceList& list, const glm::dmat4& parent,
                   const std::string& prefix, std::vector<const Node*>& groups, int surface,
                   std::vector<MergeInputPiece>& out, uint64_t& tsig, uint64_t& gsig) {
  for (const Instance& in : list.items) {
    if (!in.target || !in.target->is_geometry()) continue;
    // An instance switched off (lod SLF_OFF) contributes nothing to the merge; switching
    // it is a topology change.
    tsig = mix(tsig, in.lod().as_int() == 0 ? 3 : 4);
    if (in.lod().as_int() == 0) continue;
    auto& g = static_cast<GeometryNode&>(*in.target);
    if (!ctx.refresh(g)) continue;  // instances itself, or nested too deep: cut (reported)
    if (std::find(groups.begin(), groups.end(), &g) != groups.end()) {
      ctx.report_cycle(g);
      continue;
    }
    if (g.kind() == NodeKind::Group && groups.size() >= size_t(kMaxInstanceDepth)) {
      ctx.report_too_deep(g);
      continue;
    }
    // The instance's surface, then the node's own (an object's `surface` beats the
    // instance's, as in the frame builder).
    const int s = inner_surface(ctx, g.common.surface, inner_surface(ctx, in.surface(), surface, tsig), tsig);
    glm::dmat4 m = parent * in.matrix();
    // A mirrored placement reverses the facets it contributes: that is a topology change.
    tsig = mix(tsig, glm::determinant(m) < 0.0 ? 1 : 2);
    std::string path = prefix.empty() ? in.id : prefix + "." + in.id;
    gsig = mix(gsig, in.transform_version());
    if (g.kind() == NodeKind::Group) {
      tsig = mix(tsig, reinterpret_cast<uintptr_t>(&g));
      groups.push_back(&g);
      gather(ctx, static_cast<GroupNode&>(g).instances, m, path, groups, s, out, tsig, gsig);
      groups.pop_back();
      continue;
    }
    MergeInputPiece p;
    p.node = &g;
    p.transform = m;
    p.origin = path;
    p.surface = s;
    out.push_back(p);
    tsig = mix(mix(tsig, reinterpret_cast<uintptr_t>(&g)), g.output().topology_version);
    gsig = mix(gsig, g.output().geometry_version);
  }
}

void gather_pieces(RefreshContext& ctx, const InstanceList& list, std::vector<MergeInputPiece>& out,
                   uint64_t& topology_sig, uint64_t& geometry_sig) {
  out.clear();
  topology_sig = 11;
  geometry_sig = 13;
  std::vector<const Node*> groups;
  gather(ctx, list, glm::dmat4(1.0), "", groups, -1, out, topology_sig, geometry_sig);
}

}  // namespace slv::scene
