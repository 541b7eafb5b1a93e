// `object id ( face ... ) [common fields] endobject`: a set of faces sharing points.
// Its output is the faces as a FacetSet (points shared by faces become shared
// vertices) and its draw buffers; only point moves re-run, positions only.
#pragma once

#include "scene/basic_nodes.h"
#include "scene/node.h"

namespace slv::scene {

void read_common_fields(const slf::Statement& st, CommonFields& c);

class ObjectNode : public GeometryNode {
 public:
  ObjectNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  void refresh(RefreshContext& ctx) override;

  // Facets read from a file (`slide import`, parselib): no faces to resolve.
  void set_imported(FacetSet facets);

  std::vector<std::string> face_ids;
  std::vector<const FaceNode*> faces;

 private:
  void build_topology(Scene& s);
  std::vector<const PointNode*> vertex_points_;  // vertex index -> point
  uint64_t topo_sig_ = 0, geom_sig_ = 0;
  bool resolved_ = false;
  bool imported_ = false;
};

}  // namespace slv::scene
