// The scene: every node by name space, built from parsed statements (file or
// `slide create`), resolved after tclinit, evaluated once per frame, flattened into a
// draw list. Owns the slot table that drives dirty tracking.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "scene/draw_list.h"
#include "scene/node.h"
#include "scene/path.h"
#include "scene/script_engine.h"
#include "scene/slot.h"
#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::scene {

class PointNode;
class FaceNode;
class SurfaceNode;
class WindowNode;
class ViewportNode;
class RenderNode;

struct FrameOptions {
  int default_width = 800, default_height = 600;     // the default view's window
  int screen_width = 1600, screen_height = 1200;     // window sizes are fractions of this
};

class Scene {
 public:
  explicit Scene(Diagnostics& diags);
  ~Scene();

  // ---- building -------------------------------------------------------------------
  // Creates the node a statement describes (replacing one of the same name and kind).
  // Returns nullptr, with a diagnostic, for statements that are not nodes.
  Node* add(const slf::Statement& st);
  void add_file(const slf::SceneFile& file);
  // Takes a node built elsewhere (an imported object); `st` is kept as its statement.
  Node* adopt(std::unique_ptr<Node> node, const slf::Statement& st);
  // Deletes a node; `type` is a statement keyword ("object", "point", ...). Deleting an
  // instanceable node also deletes the instances that refer to it.
  bool remove(std::string_view type, const std::string& id, std::string* error);
  // Removes one instance from a group-like node.
  bool remove_instance(const std::string& group_id, const std::string& instance_id);
  // Adds an instance (the `slide create instance IID GROUP TARGET` form).
  bool add_instance(const std::string& group_id, const slf::Statement& instance, std::string* error);

  // ---- per frame ------------------------------------------------------------------
  // Resolves names if anything was added or removed since the last call.
  void resolve();
  // Registers new scripts with the engine and evaluates new macros.
  void compile_scripts(ScriptEngine& engine);
  // Evaluates every dynamic value; returns how many changed.
  size_t evaluate(ScriptEngine& engine);
  // Re-evaluates what changed (children before parents). A long evaluation reports to
  // the progress listener of this thread, if any (util/progress.h), which may cancel it.
  void refresh();
  // The last refresh() was cancelled part way.
  bool refresh_cancelled() const { return cancelled_; }
  void build_frame(Frame& frame, const FrameOptions& options = {});
  uint64_t frame_number() const { return frame_; }

  // ---- lookups --------------------------------------------------------------------
  const PointNode* find_point(const std::string& id) const;
  const FaceNode* find_face(const std::string& id) const;
  const SurfaceNode* find_surface(const std::string& id) const;
  Node* find_node(const std::string& id) const;  // instanceable: objects, groups, ...
  const WindowNode* find_window(const std::string& id) const;
  const ViewportNode* find_viewport(const std::string& id) const;
  GeometryNode* find_geometry(const std::string& id) const;
  int surface_index(const SurfaceNode* s) const;
  int surface_index(const std::string& id) const;  // -1 if unknown
  // Checks that a path names something; reports what is wrong.
  bool check_path(const Path& p, const std::string& what, Diagnostics& d) const;
  // Resolves a path to its node and world (path-to-world) matrix.
  Node* resolve_path(const Path& p, glm::dmat4* world) const;

  // Every node in creation order (for `slide list`, stats and the overlay).
  std::vector<Node*> nodes() const;
  std::vector<Node*> nodes_of(std::string_view keyword) const;
  Node* find(std::string_view keyword, const std::string& id) const;
  const std::vector<const RenderNode*>& renders() const { return renders_; }
  Diagnostics& diags() { return diags_; }
  // The statement a node was built from (for `slide set` / `slide get`).
  const slf::Statement* statement_of(const Node* n) const;

 private:
  struct Table {
    std::map<std::string, std::unique_ptr<Node>> byid;
  };
  Table& table_for(NodeKind k);
  const Table* table_for_keyword(std::string_view keyword) const;
  void changed_structure() { resolve_needed_ = slots_needed_ = true; }

  Diagnostics& diags_;
  Table points_, faces_, surfaces_, nodes_, windows_, viewports_;
  std::vector<std::unique_ptr<RenderNode>> render_nodes_;
  std::vector<const RenderNode*> renders_;
  std::vector<Node*> order_;  // creation order
  std::map<const Node*, slf::Statement> statements_;
  std::map<const SurfaceNode*, int> surface_index_;
  std::vector<const SurfaceNode*> surfaces_by_index_;
  SlotTable slots_;
  bool resolve_needed_ = true, slots_needed_ = true;
  uint64_t frame_ = 0;
  bool cancelled_ = false;  // the last refresh() was cancelled
};

}  // namespace slv::scene
