// `mesh id ... endmesh` (seed, "mesh"): vertices, facets, vertex and edge properties,
// all local to the mesh. The quad-edge structure is built once; when only dynamic
// vertex coordinates change, positions are updated without rebuilding
// (stats: topology_builds stays 1, geometry_updates grows). A sharpness or corner
// change updates the attributes in place and bumps the output's topology version, so
// a subdivision node above rebuilds its tables.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "quadedge/builder.h"
#include "quadedge/mesh.h"
#include "scene/node.h"

namespace slv::scene {

class MeshNode : public GeometryNode {
 public:
  MeshNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  void refresh(RefreshContext& ctx) override;
  const qe::Mesh* mesh() const override { return built_ ? &mesh_ : nullptr; }

  struct Vertex {
    std::string id;
    SourceLoc loc;
    std::vector<Slot> xyz, normal, texture;
    std::string property;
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
  std::map<std::string, Slot> vertex_type;       // vertexproperty id -> type
  std::map<std::string, Slot> edge_sharpness;    // edgeproperty id -> sharpness

 private:
  void build(Diagnostics& d);
  void apply_tags(Diagnostics* d);
  uint64_t tags_version() const;
  uint64_t positions_version() const;

  qe::Mesh mesh_;
  qe::BuildReport report_;
  std::vector<qe::QEdge> tagged_edges_;  // per Edge: its quarter-edge, or kNone
  bool built_ = false;
  uint64_t pos_sig_ = 0, tag_sig_ = 0;
};

}  // namespace slv::scene
