// `generalface id ( outer point ... ) contour ( point ... ) ... [fields] endgeneralface`
// (seed, "generalface"; spec 11.3): a planar face with holes, triangulated as a
// constrained Delaunay triangulation; optionally its generalized Voronoi diagram and
// Euclidean offset contours. The diagram is cached: changing only offsets/offsetmin/
// offsetmax (view inputs) re-traces the contours from it (stats: voronoi_builds vs
// offset_traces).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "algorithms/delaunay/delaunay.h"
#include "algorithms/generalface/generalface.h"
#include "quadedge/mesh.h"
#include "scene/node.h"
#include "scene/point_list.h"

namespace slv::scene {

class GeneralFaceNode : public GeometryNode {
 public:
  GeneralFaceNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  const qe::Mesh* mesh() const override { return &mesh_; }

 protected:
  void add_inputs(RefreshContext& ctx, InputSignatures& in) override;
  void evaluate_topology(RefreshContext& ctx) override;
  void evaluate_view(RefreshContext& ctx) override;

 private:
  void read_input();
  void draw_offsets(RefreshContext& ctx, const algo::SegmentVoronoi& vd);
  void draw_voronoi(RefreshContext& ctx, const algo::SegmentVoronoi& vd, glm::dvec3 lo, glm::dvec3 hi);

  PointList outer_;
  std::vector<PointList> contours_;
  algo::GeneralFaceInput input_;
  algo::OffsetCache cache_;
  glm::dvec3 lo_{0.0}, hi_{0.0};
  double tol_ = 1e-3;
  qe::Mesh mesh_;
};

}  // namespace slv::scene
