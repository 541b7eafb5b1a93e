#include "scene/scene.h"

#include <algorithm>

#include "scene/instances.h"
#include "scene/nodes/face.h"
#include "scene/nodes/point.h"
#include "scene/nodes/render.h"
#include "scene/nodes/surface.h"
#include "scene/nodes/viewport.h"
#include "scene/nodes/window.h"
#include "scene/node_factory.h"
#include "scene/literal_checks.h"

namespace slv::scene {

Scene::Scene(Diagnostics& diags) : diags_(diags) {}
Scene::~Scene() = default;

Scene::Table& Scene::table_for(NodeKind k) {
  switch (k) {
    case NodeKind::Point: return points_;
    case NodeKind::Face: return faces_;
    case NodeKind::Surface: return surfaces_;
    case NodeKind::Window: return windows_;
    case NodeKind::Viewport: return viewports_;
    default: return nodes_;
  }
}

const Scene::Table* Scene::table_for_keyword(std::string_view kw) const {
  if (kw == "point") return &points_;
  if (kw == "face") return &faces_;
  if (kw == "surface") return &surfaces_;
  if (kw == "window") return &windows_;
  if (kw == "viewport") return &viewports_;
  if (kw == "render") return nullptr;
  return &nodes_;
}

Node* Scene::add(const slf::Statement& st) {
  NodeFactory factory = find_node_factory(st.keyword);
  if (!factory) {
    diags_.error(st.loc, "'" + st.keyword + "' is not a statement that creates a node");
    return nullptr;
  }
  check_literals(st, diags_);
  return adopt(factory(st, diags_), st);
}

Node* Scene::adopt(std::unique_ptr<Node> node, const slf::Statement& st) {
  Node* raw = node.get();
  statements_[raw] = st;
  changed_structure();
  if (raw->kind() == NodeKind::Render) {
    render_nodes_.emplace_back(static_cast<RenderNode*>(node.release()));
    renders_.push_back(render_nodes_.back().get());
    order_.push_back(raw);
    return raw;
  }
  if (st.id.empty()) {
    diags_.error(st.loc, st.keyword + ": missing id");
    return nullptr;
  }
  Table& t = table_for(raw->kind());
  auto it = t.byid.find(st.id);
  if (it != t.byid.end()) {
    // Redefinition replaces (Tcl scenes re-create nodes when a slider changes).
    order_.erase(std::remove(order_.begin(), order_.end(), it->second.get()), order_.end());
    if (it->second->kind() == NodeKind::Surface) {
      // Keep the surface index stable so facets referring to it stay valid.
      int idx = surface_index(static_cast<const SurfaceNode*>(it->second.get()));
      surface_index_.erase(static_cast<const SurfaceNode*>(it->second.get()));
      if (idx >= 0) {
        surfaces_by_index_[static_cast<size_t>(idx)] = static_cast<const SurfaceNode*>(raw);
        surface_index_[static_cast<const SurfaceNode*>(raw)] = idx;
      }
    }
    // Instances added from Tcl (`slide create instance`) survive a redefinition
    // that brings none of its own.
    if (raw->is_geometry() && it->second->is_geometry()) {
      auto* newl = const_cast<InstanceList*>(static_cast<GeometryNode*>(raw)->instance_list());
      auto* oldl = const_cast<InstanceList*>(static_cast<GeometryNode*>(it->second.get())->instance_list());
      if (newl && oldl && newl->items.empty()) newl->items = std::move(oldl->items);
    }
    statements_.erase(it->second.get());
    it->second = std::move(node);
  } else {
    if (raw->kind() == NodeKind::Surface) {
      surface_index_[static_cast<const SurfaceNode*>(raw)] = static_cast<int>(surfaces_by_index_.size());
      surfaces_by_index_.push_back(static_cast<const SurfaceNode*>(raw));
    }
    t.byid.emplace(st.id, std::move(node));
  }
  order_.push_back(raw);
  return raw;
}

void Scene::add_file(const slf::SceneFile& file) {
  for (const slf::Statement& st : file.statements) add(st);
}

bool Scene::remove(std::string_view type, const std::string& id, std::string* error) {
  if (type == "render") {
    if (error) *error = "render statements cannot be deleted by id";
    return false;
  }
  const Table* ct = table_for_keyword(type);
  Table& t = const_cast<Table&>(*ct);
  auto it = t.byid.find(id);
  if (it == t.byid.end() || (&t == &nodes_ && it->second->keyword() != type &&
                             !(type == "group" && it->second->keyword() == "arealight"))) {
    if (error) *error = "no " + std::string(type) + " named '" + id + "'";
    return false;
  }
  Node* dead = it->second.get();
  if (dead->kind() == NodeKind::Surface) {
    int idx = surface_index(static_cast<const SurfaceNode*>(dead));
    if (idx >= 0) surfaces_by_index_[static_cast<size_t>(idx)] = nullptr;
    surface_index_.erase(static_cast<const SurfaceNode*>(dead));
  }
  // Deleting an instanceable node deletes the instances that refer to it.
  if (&t == &nodes_) {
    for (auto& [name, n] : nodes_.byid) {
      if (!n->is_geometry()) continue;
      auto* list = const_cast<InstanceList*>(static_cast<GeometryNode*>(n.get())->instance_list());
      if (!list) continue;
      std::erase_if(list->items, [&](const Instance& in) { return in.target_id == id; });
    }
  }
  order_.erase(std::remove(order_.begin(), order_.end(), dead), order_.end());
  statements_.erase(dead);
  t.byid.erase(it);
  changed_structure();
  return true;
}

bool Scene::remove_instance(const std::string& group_id, const std::string& instance_id) {
  GeometryNode* g = find_geometry(group_id);
  if (!g || !g->instance_list()) return false;
  auto* list = const_cast<InstanceList*>(g->instance_list());
  size_t before = list->items.size();
  std::erase_if(list->items, [&](const Instance& in) { return in.id == instance_id; });
  changed_structure();
  return list->items.size() != before;
}

bool Scene::add_instance(const std::string& group_id, const slf::Statement& instance,
                         std::string* error) {
  GeometryNode* g = find_geometry(group_id);
  if (!g || !g->instance_list()) {
    if (error) *error = "no group-like node named '" + group_id + "'";
    return false;
  }
  auto* list = const_cast<InstanceList*>(g->instance_list());
  check_literals(instance, diags_);
  Instance in = read_instance(instance, g->keyword() + " " + g->id(), diags_);
  // The same instance id again replaces the old one (scripts rebuild instances).
  std::erase_if(list->items, [&](const Instance& old) { return old.id == in.id; });
  list->items.push_back(std::move(in));
  changed_structure();
  return true;
}

void Scene::resolve() {
  if (slots_needed_) {
    slots_.clear();
    for (Node* n : order_) n->collect_slots(slots_);
    slots_needed_ = false;
  }
  if (!resolve_needed_) return;
  // Renders last: their paths walk instances that the other nodes resolve.
  for (Node* n : order_)
    if (n->kind() != NodeKind::Render) n->resolve(*this, diags_);
  for (Node* n : order_)
    if (n->kind() == NodeKind::Render) n->resolve(*this, diags_);
  resolve_needed_ = false;
}

void Scene::compile_scripts(ScriptEngine& engine) {
  resolve();
  slots_.compile(engine, diags_);
}

size_t Scene::evaluate(ScriptEngine& engine) {
  compile_scripts(engine);
  return slots_.evaluate(engine, diags_);
}

void Scene::refresh() {
  resolve();
  ++frame_;
  RefreshContext ctx(*this, diags_, frame_);
  cancelled_ = false;
  try {
    for (Node* n : order_)
      if (n->is_geometry()) ctx.refresh(static_cast<GeometryNode&>(*n));
  } catch (const progress::Cancelled&) {
    // Esc during a long evaluation (util/progress.h): the node said so and keeps its
    // previous output; the nodes after it are refreshed next frame.
    cancelled_ = true;
  }
}

// ---- lookups ----------------------------------------------------------------------
template <class T>
static T* lookup(const std::map<std::string, std::unique_ptr<Node>>& m, const std::string& id) {
  auto it = m.find(id);
  return it == m.end() ? nullptr : static_cast<T*>(it->second.get());
}

const PointNode* Scene::find_point(const std::string& id) const { return lookup<PointNode>(points_.byid, id); }
const FaceNode* Scene::find_face(const std::string& id) const { return lookup<FaceNode>(faces_.byid, id); }
const SurfaceNode* Scene::find_surface(const std::string& id) const { return lookup<SurfaceNode>(surfaces_.byid, id); }
Node* Scene::find_node(const std::string& id) const { return lookup<Node>(nodes_.byid, id); }
const WindowNode* Scene::find_window(const std::string& id) const { return lookup<WindowNode>(windows_.byid, id); }
const ViewportNode* Scene::find_viewport(const std::string& id) const { return lookup<ViewportNode>(viewports_.byid, id); }
GeometryNode* Scene::find_geometry(const std::string& id) const {
  Node* n = find_node(id);
  return n && n->is_geometry() ? static_cast<GeometryNode*>(n) : nullptr;
}

Node* Scene::find(std::string_view keyword, const std::string& id) const {
  if (keyword == "render") return nullptr;
  const Table* t = table_for_keyword(keyword);
  auto it = t->byid.find(id);
  if (it == t->byid.end()) return nullptr;
  if (t == &nodes_ && it->second->keyword() != keyword) return nullptr;
  return it->second.get();
}

int Scene::surface_index(const SurfaceNode* s) const {
  auto it = surface_index_.find(s);
  return it == surface_index_.end() ? -1 : it->second;
}
int Scene::surface_index(const std::string& id) const { return surface_index(find_surface(id)); }

std::vector<Node*> Scene::nodes() const { return order_; }

const slf::Statement* Scene::statement_of(const Node* n) const {
  auto it = statements_.find(n);
  return it == statements_.end() ? nullptr : &it->second;
}
std::vector<Node*> Scene::nodes_of(std::string_view keyword) const {
  std::vector<Node*> out;
  for (Node* n : order_)
    if (n->keyword() == keyword) out.push_back(n);
  return out;
}

Node* Scene::resolve_path(const Path& p, glm::dmat4* world) const {
  glm::dmat4 m(1.0);
  if (p.parts.empty()) return nullptr;
  Node* node = find_node(p.parts[0]);
  if (!node) return nullptr;
  for (size_t i = 1; i < p.parts.size(); ++i) {
    const std::string& part = p.parts[i];
    if (i + 1 == p.parts.size() && node->id() == part) break;  // names the target
    const InstanceList* list =
        node->is_geometry() ? static_cast<GeometryNode*>(node)->instance_list() : nullptr;
    const Instance* in = list ? list->find(part) : nullptr;
    if (!in || !in->target) return nullptr;
    m = m * in->matrix();
    node = in->target;
  }
  if (world) *world = m;
  return node;
}

bool Scene::check_path(const Path& p, const std::string& what, Diagnostics& d) const {
  if (p.text.empty()) return false;
  if (!resolve_path(p, nullptr)) {
    d.error_once(p.loc, what + ": path '" + p.text + "' does not name an instanced node");
    return false;
  }
  return true;
}

}  // namespace slv::scene
