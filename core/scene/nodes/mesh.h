// `mesh id ... endmesh` (seed, "mesh"): vertices, facets, vertex and edge properties,
// all local to the mesh. The quad-edge structure is built once; when only dynamic
// vertex coordinates change, positions are updated without rebuilding
// (stats: topology_builds stays 1, geometry_updates grows). A sharpness or corner
// change is a topology input (the declarations give vertexproperty `type` and
// edgeproperty `sharpness` that role): the tags are re-applied in place and the
// output's topology version bumps, so a subdivision node above rebuilds its tables.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "quadedge/builder.h"
#include "quadedge/mesh.h"
#include "scene/field_values.h"
#include "scene/node.h"

namespace slv::scene {

class MeshNode : public GeometryNode {
 public:
  MeshNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  const qe::Mesh* mesh() const override { return built_ ? &mesh_ : nullptr; }

  struct Vertex {
    std::string id;
    SourceLoc loc;
    std::vector<Slot> xyz;   // the positional coordinates
    FieldValues fields;      // normal, texture, vertexproperty
    std::string property;
    bool has_normal() const { return fields.written("normal"); }
  };
  struct Edge {
    std::string id;
    SourceLoc loc;
    std::string v0, v1, property;
  };
  std::vector<Vertex> vertices;
  std::vector<std::vector<uint32_t>> facets;     // vertex indices
  std::vector<std::string> facet_ids;
  std::vector<Edge> edges;
  std::map<std::string, FieldValues> vertex_properties;  // id -> type
  std::map<std::string, FieldValues> edge_properties;    // id -> sharpness

 protected:
  void add_inputs(RefreshContext& ctx, InputSignatures& in) override;
  void evaluate_topology(RefreshContext& ctx) override;
  bool evaluate_geometry(RefreshContext& ctx) override;
  void publish(bool topology_changed) override;

 private:
  void build(Diagnostics& d);
  void apply_tags();

  qe::Mesh mesh_;
  qe::BuildReport report_;
  std::vector<qe::QEdge> tagged_edges_;  // per Edge: its quarter-edge, or kNone
  bool built_ = false;
};

}  // namespace slv::scene
