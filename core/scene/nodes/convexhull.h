// `convexhull id ( point ... ) [accuracy f] [common fields] endconvexhull` (seed,
// "convexhull"): the 3D convex hull of the points (algorithms/hull). Moving points
// change a hull's topology in general, so every move recomputes it.
#pragma once

#include "quadedge/mesh.h"
#include "scene/node.h"
#include "scene/point_list.h"

namespace slv::scene {

class ConvexHullNode : public GeometryNode {
 public:
  ConvexHullNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  const qe::Mesh* mesh() const override { return &mesh_; }

 protected:
  void add_inputs(RefreshContext& ctx, InputSignatures& in) override;
  void evaluate_topology(RefreshContext& ctx) override;

 private:
  PointList points_;
  qe::Mesh mesh_;
  uint64_t recomputes_ = 0;
};

}  // namespace slv::scene
