// `terrain id ( point ... ) [type f] [voronoi f] [accuracy f] [random f]
// [drawdelaunay f] [drawvertices f] [common fields] endterrain` (seed, "terrain";
// spec 11.2): the Delaunay triangulation of the points' XY, lifted to their heights,
// and optionally their Voronoi diagram under it. When points move, the triangulation
// is repaired by edge flips from the previous one where no triangle inverted (stats:
// delaunay_flip_repairs, delaunay_rebuilds).
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "algorithms/delaunay/delaunay.h"
#include "geom/predicates.h"
#include "quadedge/mesh.h"
#include "scene/node.h"
#include "scene/point_list.h"

namespace slv::scene {

class TerrainNode : public GeometryNode {
 public:
  TerrainNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  const qe::Mesh* mesh() const override { return &mesh_; }

 protected:
  void add_inputs(RefreshContext& ctx, InputSignatures& in) override;
  void evaluate_topology(RefreshContext& ctx) override;
  bool evaluate_geometry(RefreshContext& ctx) override;
  void evaluate_view(RefreshContext& ctx) override;

 private:
  geom::Accuracy accuracy() const;
  void read_points();
  void triangulate(RefreshContext& ctx);
  void warn_if_quadratic(RefreshContext& ctx, algo::DelaunayType type);
  void lift();
  void build_voronoi(const std::vector<glm::dvec2>& xy, const std::vector<glm::dvec3>& pts);

  PointList points_;
  std::vector<glm::dvec3> pts_;
  std::vector<glm::dvec2> xy_, last_xy_;
  qe::Mesh mesh_;
  double voronoi_plane_z_ = 0.0;
  uint64_t repairs_ = 0, rebuilds_ = 0;
};

}  // namespace slv::scene
