// Instances. An instance places a target node (object, group, mesh-family node,
// camera, light) with transforms applied in written order and optional
// surface/shading/lod (its declared fields). Group-like nodes (group, arealight, and
// the mesh containers subdivision/offset/dual/mirror) hold an InstanceList; containers
// gather their pieces through it.
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "scene/node.h"
#include "scene/transform.h"
#include "slf/ast.h"

namespace slv::scene {

struct Instance {
  std::string id;         // path component; defaults to the target id
  std::string target_id;
  SourceLoc loc;
  Node* target = nullptr;  // resolved
  FieldValues fields;      // surface, shading, lod, solid (the instance declaration)
  std::vector<TransformOp> ops;

  // Read every frame (frame builder, container gathering): by index, not by name.
  const Slot& surface() const { return fields.scalar(attr_index[0]); }
  const Slot& shading() const { return fields.scalar(attr_index[1]); }
  const Slot& lod() const { return fields.scalar(attr_index[2]); }
  size_t attr_index[3] = {0, 0, 0};  // of surface, shading, lod in `fields`

  glm::dmat4 matrix() const { return compose(ops); }
  uint64_t transform_version() const;
};

// Reads an `instance` statement (file form) into an Instance; `owner` names the group
// it is in, for messages ("group g").
Instance read_instance(const slf::Statement& st, const std::string& owner, Diagnostics& d);

class InstanceList {
 public:
  std::vector<Instance> items;
  void read_children(const slf::Statement& st, const std::string& owner, Diagnostics& d);
  void collect_slots(SlotTable& t);
  void resolve(Scene& s, const std::string& owner, Diagnostics& d);
  const Instance* find(const std::string& instance_id) const;
};


// One piece of a container's input: a node's facets brought into the container frame.
struct MergeInputPiece {
  const GeometryNode* node = nullptr;
  glm::dmat4 transform{1.0};
  std::string origin;  // instance path inside the container, for reports
  int surface = -1;    // inherited surface index for facets that have none
};

// Walks a container's instances (through nested groups), refreshing every geometry
// node it reaches, and lists the pieces with their accumulated transforms.
// topology_sig changes when the set of pieces or a piece's connectivity changes;
// geometry_sig when a piece's positions or a transform changes.
void gather_pieces(RefreshContext& ctx, const InstanceList& list, std::vector<MergeInputPiece>& out,
                   uint64_t& topology_sig, uint64_t& geometry_sig);

}  // namespace slv::scene
