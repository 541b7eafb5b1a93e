// Can this be 3D-printed? The checks a slicer would trip over, on the meshes the
// current frame draws (`--print-check`): closed (no boundary edges), manifold at every
// vertex (one fan of facets, not two touching at a point), oriented outward (positive
// volume; the quad-edge kernel keeps the facets consistently oriented, so a negative
// volume means inside out), free of self-intersections (exact predicates, as the
// offset node counts them), and the thinnest wall, estimated by casting rays inward
// from facet centres. Each mesh is checked in its node's own frame and units; two
// instances that overlap each other are not looked for.
#pragma once

#include <string>
#include <vector>

#include "quadedge/mesh.h"

namespace slv::scene {

class Scene;
struct Frame;

struct PrintReport {
  std::string node;                 // "subdivision oDemo"
  size_t facets = 0, boundary_edges = 0, nonmanifold_vertices = 0, self_intersections = 0;
  double volume = 0;
  double thinnest_wall = -1;        // -1: not estimated (open mesh, no facets)
  size_t wall_samples = 0, facets_total = 0;
  bool printable = false;
  std::string line() const;         // one line: the verdict and the numbers
};

// `ray_budget` caps the ray-triangle tests of the wall estimate (facets sampled evenly).
PrintReport print_check(const qe::Mesh& m, size_t ray_budget = 30000000);

// Every mesh the frame draws (each node once, however often it is instanced).
std::vector<PrintReport> print_check_frame(const Scene& scene, const Frame& frame);

}  // namespace slv::scene
