#ifdef SLV_HAVE_OVERLAY
#include "main/overlay_model.h"

#include <algorithm>
#include <set>
#include <vector>
#include <sstream>

#include "main/app.h"
#include "scene/instances.h"

namespace slv::app {

namespace {

// `path` holds the nodes from the root down to n's parent: a node met again on it
// instances itself, and is listed once more but not expanded (expanding it would
// repeat the chain, exponentially often when a node instances itself twice).
void add_tree(const scene::Node* n, int depth, overlay::OverlayModel& m,
              std::vector<const scene::Node*>& path) {
  if (!n || path.size() > size_t(scene::kMaxInstanceDepth)) return;  // too deep: cut (reported)
  const bool cycle = std::find(path.begin(), path.end(), n) != path.end();
  m.tree.push_back({n->id(), n->keyword() + " " + n->id() + (cycle ? " (instances itself: cut)" : ""), depth});
  if (cycle || !n->is_geometry()) return;
  const scene::InstanceList* l = static_cast<const scene::GeometryNode*>(n)->instance_list();
  if (!l) return;
  path.push_back(n);
  for (const scene::Instance& in : l->items) {
    m.tree.push_back({in.target_id, "instance " + in.id + " -> " + in.target_id, depth + 1});
    add_tree(in.target, depth + 2, m, path);
  }
  path.pop_back();
}

std::string scalar_text(const slf::Scalar& s) {
  switch (s.kind) {
    case slf::Scalar::Kind::Number: {
      std::ostringstream o;
      o << s.number;
      return o.str();
    }
    case slf::Scalar::Kind::Dynamic: return "{" + s.text + "}";
    case slf::Scalar::Kind::Macro: return "%{" + s.text + "}%";
    default: return s.text;
  }
}

}  // namespace

void fill_overlay_model(App& app, overlay::OverlayModel& m) {
  scene::Scene& s = app.scene();
  m.tree.clear();
  // Roots: nodes nothing instances.
  std::set<const scene::Node*> instanced;
  for (scene::Node* n : s.nodes())
    if (n->is_geometry())
      if (const scene::InstanceList* l = static_cast<scene::GeometryNode*>(n)->instance_list())
        for (const scene::Instance& in : l->items) instanced.insert(in.target);
  std::vector<const scene::Node*> path;
  for (scene::Node* n : s.nodes())
    if (n->is_geometry() && !instanced.count(n)) add_tree(n, 0, m, path);
  m.fields.clear();
  if (scene::GeometryNode* g = s.find_geometry(m.selected))
    if (const slf::Statement* st = s.statement_of(g))
      for (const slf::Field& f : st->fields) {
        overlay::Field of;
        of.name = f.name;
        std::string v;
        bool dyn = false;
        for (const slf::Arg& a : f.args) {
          if (!v.empty()) v += ' ';
          if (a.is_list) v += '(';
          for (size_t i = 0; i < a.elems.size(); ++i) {
            v += (i ? " " : "") + scalar_text(a.elems[i]);
            dyn |= !a.elems[i].is_literal();
          }
          if (a.is_list) v += ')';
        }
        of.value = v;
        of.dynamic = dyn;
        if (dyn) of.source = v;
        of.editable = !dyn && f.args.size() == 1 && !f.args[0].is_list;
        m.fields.push_back(of);
      }
  m.stats.clear();
  for (scene::Node* n : s.nodes()) {
    if (!n->is_geometry() || n->kind() == scene::NodeKind::Group) continue;
    const scene::NodeStats& st = static_cast<scene::GeometryNode*>(n)->stats();
    overlay::NodeStats os;
    os.id = n->id();
    os.type = n->keyword();
    os.vertices = st.vertices;
    os.edges = st.edges;
    os.facets = st.facets;
    os.boundary_edges = st.boundary_edges;
    os.topology_builds = st.topology_builds;
    os.geometry_updates = st.geometry_updates;
    os.topology_ms = st.eval_ms;
    m.stats.push_back(os);
  }
  m.frame_ms = app.mean_frame_ms();
  m.diagnostics.clear();
  for (const Diagnostic& d : app.diags().all()) m.diagnostics.push_back(app.diags().format(d));
  m.key_help = {"w  wireframe overlay", "c  control meshes", "b  boundary highlight", "n  normals",
                "space  pause/resume time", "r  restart time", "s  screenshot", "F1  this overlay",
                "f  frame all", "Home  reset view", "1/2/3  CAD/EXPLORE/FLY", "q/Esc  quit"};
}

void apply_overlay_edits(App& app, const overlay::OverlayModel& m) {
  for (const auto& e : m.edits) {
    scene::Node* n = app.scene().find_geometry(e.node);
    if (!n) continue;
    // The same path as a script: `slide set TYPE ID -field value`.
    Tcl_Obj* cmd = Tcl_NewListObj(0, nullptr);
    for (const std::string& w : {std::string("slide"), std::string("set"), n->keyword(), e.node, "-" + e.field, e.value})
      Tcl_ListObjAppendElement(nullptr, cmd, Tcl_NewStringObj(w.c_str(), -1));
    Tcl_IncrRefCount(cmd);
    app.session().eval(Tcl_GetString(cmd), "overlay edit of " + e.node + " " + e.field);
    Tcl_DecrRefCount(cmd);
  }
}

}  // namespace slv::app
#endif
