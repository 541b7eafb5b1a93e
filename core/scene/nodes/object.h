// `object id ( face ... ) [common fields] endobject` (spec 3.5): a set of faces sharing
// points. Its output is the faces as a FacetSet (points shared by faces become shared
// vertices) and its draw buffers; when only points move, positions only.
#pragma once

#include <string>
#include <vector>

#include "scene/node.h"

namespace slv::scene {

class FaceNode;
class PointNode;

class ObjectNode : public GeometryNode {
 public:
  ObjectNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;

  // Facets read from a file (`slide import`, parselib): no faces to resolve.
  void set_imported(FacetSet facets);

  std::vector<std::string> face_ids;
  std::vector<const FaceNode*> faces;

 protected:
  void add_inputs(RefreshContext& ctx, InputSignatures& in) override;
  void evaluate_topology(RefreshContext& ctx) override;
  bool evaluate_geometry(RefreshContext& ctx) override;
  void publish(bool topology_changed) override;

 private:
  std::vector<const PointNode*> vertex_points_;  // vertex index -> point
  bool resolved_ = false;
  bool imported_ = false;
};

}  // namespace slv::scene
