// Container nodes (subdivision, offset, dual, mirror): their `instance` children are
// brought into the node's frame and merged into one control mesh
// (algorithms/container/merge.h), which the node then turns into its result.
// ContainerNode does the shared part inside the refresh skeleton: gathering the pieces
// (their signatures are the node's topology and geometry inputs), merging them again
// when their connectivity changed or only moving the merged positions when they moved,
// boundary reports, the control-mesh and boundary overlays, publishing the result. A
// container kind adds only its result:
//   rebuild_result()  a topology input changed (control connectivity, type, levels)
//   update_result()   only control positions or a geometry field moved
#pragma once

#include "algorithms/container/merge.h"
#include "scene/instances.h"
#include "scene/mesh_output.h"
#include "scene/node.h"

namespace slv::scene {

class ContainerNode : public GeometryNode {
 public:
  ContainerNode(NodeKind kind, const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  void resolve(Scene& s, Diagnostics& d) override;
  const InstanceList* instance_list() const override { return &instances; }
  const qe::Mesh* mesh() const override { return result_mesh(); }

  InstanceList instances;
  // The merged instances in the node's frame (what the node turns into its result).
  const qe::Mesh& control() const { return control_; }

 protected:
  virtual void rebuild_result(RefreshContext& ctx) = 0;
  // Returns true if the result's topology changed anyway (e.g. a perforation appeared).
  virtual bool update_result(RefreshContext& ctx) = 0;
  virtual const qe::Mesh* result_mesh() const = 0;
  // Subdivision and dual expect a closed control mesh: their boundary edges are
  // warned about and drawn red. Offset and mirror take open surfaces as normal input.
  virtual bool needs_closed() const { return true; }
  std::string what() const { return keyword() + " " + id(); }

 private:
  void add_inputs(RefreshContext& ctx, InputSignatures& in) final;
  void evaluate_topology(RefreshContext& ctx) final;
  bool evaluate_geometry(RefreshContext& ctx) final;
  void evaluate_view(RefreshContext& ctx) final;
  void publish(bool topology_changed) final;
  // Brings the control mesh up to date with the gathered pieces.
  void update_control(RefreshContext& ctx);
  void merge(RefreshContext& ctx);

  qe::Mesh control_;
  algo::MergeResult merge_;
  std::vector<MergeInputPiece> gathered_;
  std::vector<algo::MergePiece> pieces_;
  MeshPublisher publisher_;
  // The boundary edges of the drawn mesh (result or control), listed per topology.
  std::vector<qe::Index> boundary_edges_;
  const qe::Mesh* boundary_source_ = nullptr;
  // The pieces' signatures this frame, and those the control mesh was made from.
  uint64_t pieces_topology_ = 0, pieces_geometry_ = 0, merged_topology_ = 0, merged_geometry_ = 0;
};

}  // namespace slv::scene
