// The dual mesh: facets become vertices (at their centroids), vertices become facets.
//
// Closed meshes (no holes) use the quad-edge duality directly: the dual's quarter-edge
// 4e+r is the primal's 4e+r+1 (a Rot of every edge), so the dual has the same edge
// records (edge e of the dual crosses edge e of the primal and keeps its sharpness),
// vertex i of the dual is face i of the primal and face i of the dual is vertex i.
// No building and no hashing: O(E), and dual(dual(M)) has M's topology again.
//
// Open meshes (rule): only interior vertices (whose ring of facets is closed) become
// facets; a boundary vertex produces no facet, and holes produce no vertex. So the
// dual of an open n x m quad grid is the (n-1) x (m-1) grid of its facet centres.
// Facets of the dual of an open mesh are built through qe::build_mesh.
//
// The dual keeps the primal's orientation (outward stays outward).
//
// Surfaces: a facet of the dual stands for a vertex of the primal, so it has no facet
// of its own to inherit from; it takes the surface of the lowest-numbered facet
// around that vertex (as a Doo-Sabin vertex face among control facets does,
// subdivision/face_origin.h: where two instanced pieces meet, the piece merged
// first). A dual of a mesh whose facets all inherit (-1) inherits everywhere.
#pragma once

#include "quadedge/builder.h"
#include "quadedge/mesh.h"

namespace slv::algo {

// Centroid of a face: the average of its vertices.
glm::dvec3 face_centroid(const qe::Mesh& m, qe::Index f);

void dual_mesh(const qe::Mesh& in, qe::Mesh& out);

// The dual by the open-mesh rule, as a soup: vertex i = face i of `in` (holes give
// unused vertices), one facet per interior vertex. Used for open meshes.
qe::PolygonSoup dual_soup(const qe::Mesh& in);

}  // namespace slv::algo
