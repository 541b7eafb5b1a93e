// Container nodes (subdivision, offset, dual, mirror): their `instance` children are
// brought into the node's frame and merged into one control mesh (nodes/container/
// merge.h), which the node then turns into its result. ContainerNode does the shared
// part (gathering, merging, boundary reports, the control-mesh and boundary overlays,
// publishing the result) and decides, per frame, how much work is needed:
//   control topology or a topology parameter changed -> evaluate_topology()
//   only control positions or a geometry parameter   -> evaluate_geometry()
//   nothing                                          -> nothing
// so a subclass only adds its own evaluation.
#pragma once

#include "nodes/container/merge.h"
#include "nodes/container/tessellate.h"
#include "scene/group_node.h"
#include "scene/mesh_output.h"
#include "scene/node.h"

namespace slv::scene {

class ContainerNode : public GeometryNode {
 public:
  ContainerNode(NodeKind kind, const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  void resolve(Scene& s, Diagnostics& d) override;
  void refresh(RefreshContext& ctx) final;
  const InstanceList* instance_list() const override { return &instances; }
  const qe::Mesh* mesh() const override { return result_mesh(); }

  InstanceList instances;
  Slot drawcontrols, mergeepsilon;

 protected:
  const qe::Mesh& control() const { return control_; }
  // A signature of the parameters whose change needs a topology evaluation.
  virtual uint64_t topology_params() const = 0;
  virtual uint64_t geometry_params() const { return 0; }
  virtual void evaluate_topology(RefreshContext& ctx) = 0;
  // Returns true if the result's topology changed anyway (e.g. a perforation appeared).
  virtual bool evaluate_geometry(RefreshContext& ctx) = 0;
  virtual const qe::Mesh* result_mesh() const = 0;
  virtual void extra_slots(SlotTable&) {}
  // Subdivision and dual expect a closed control mesh: their boundary edges are
  // warned about and drawn red. Offset and mirror take open surfaces as normal input.
  virtual bool needs_closed() const { return true; }
  std::string what() const { return keyword() + " " + id(); }

 private:
  void merge(RefreshContext& ctx);
  void publish(bool topology_changed);

  qe::Mesh control_;
  nodes::MergeResult merge_;
  std::vector<MergeInputPiece> gathered_;
  std::vector<nodes::MergePiece> pieces_;
  MeshPublisher publisher_;
  uint64_t tsig_ = 0, gsig_ = 0, tparams_ = 0, gparams_ = 0;
  bool drew_controls_ = false;
};

// The factories of the four container kinds (container_nodes.cpp).
std::unique_ptr<Node> make_subdivision_node(const slf::Statement& st, Diagnostics& d);
std::unique_ptr<Node> make_offset_node(const slf::Statement& st, Diagnostics& d);
std::unique_ptr<Node> make_dual_node(const slf::Statement& st, Diagnostics& d);
std::unique_ptr<Node> make_mirror_node(const slf::Statement& st, Diagnostics& d);

}  // namespace slv::scene
