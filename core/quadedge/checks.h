// Consistency checks and topological invariants of a qe::Mesh.
//
// Euler characteristic: chi = V - E + F. With `count_holes` every hole face counts as
// a face, which is the characteristic of the closed surface obtained by capping each
// boundary loop with a disk: 2 - 2g per connected component. Without, only facets
// count (the surface with boundary: 2 - 2g - b per component). Vertices without any
// edge are not part of any component and are left out of both.
#pragma once

#include <string>
#include <vector>

#include "quadedge/mesh.h"

namespace slv::qe {

// Every violated invariant as a sentence; empty when the mesh is consistent:
//  - for every live quarter-edge e: Rot^4(e) = e, Sym = Rot^2, Onext(e) is live and
//    of the same kind (primal/dual), Oprev(Onext(e)) = e, Rot(Onext(Rot(Onext(e)))) = e;
//  - every Onext orbit of primal edges has one origin vertex, of dual edges one face;
//    every Lnext orbit one left face (so faces are exactly the Lnext orbits);
//  - vertex_edge(v) and face_edge(f) are live edges of v and f (or kNone for elements
//    without edges), each vertex has one orbit and each face one orbit;
//  - attribute arrays have their element counts.
std::vector<std::string> check_mesh(const Mesh& m, size_t max_messages = 20);

struct ComponentInfo {
  size_t vertices = 0, edges = 0, facets = 0, holes = 0;
  long euler() const { return long(vertices) - long(edges) + long(facets) + long(holes); }
  long genus() const { return (2 - euler()) / 2; }  // of the capped surface
};

struct Topology {
  size_t vertices = 0, isolated_vertices = 0, edges = 0, facets = 0, holes = 0;
  size_t boundary_edges = 0;
  std::vector<ComponentInfo> components;  // connected through edges
  long genus = 0;                         // sum over components
  // This index encoding has no Flip: any mesh that passes check_mesh is an oriented
  // surface. Non-orientable input is cut open by the builder and reported there.
  bool orientable = false;
  size_t boundary_loops() const { return holes; }
};

long euler_characteristic(const Mesh& m, bool count_holes = true);
Topology topology(const Mesh& m);

}  // namespace slv::qe
