// What every mesh-family node does with its quad-edge result: publish it as a
// FacetSet (for containers), draw buffers, stats, and the standard overlays
// (the yellow control mesh, the red boundary highlight).
#pragma once

#include "quadedge/mesh.h"
#include "scene/node.h"

namespace slv::scene {

// Facets of the mesh (holes skipped), sharp edges and corner flags.
void mesh_to_facets(const qe::Mesh& m, FacetSet& out);
// Only the positions (same topology as the last mesh_to_facets).
void mesh_positions_to_facets(const qe::Mesh& m, FacetSet& out);

// Counts and topology of `m` into `stats` (vertices, edges, facets, boundary edges,
// genus, bbox).
void mesh_stats(const qe::Mesh& m, NodeStats& stats);

// Boundary edges as red on-top thick lines; edges as a yellow wireframe.
Overlay boundary_overlay(const qe::Mesh& m);
Overlay wire_overlay(const qe::Mesh& m, OverlayKind kind, glm::vec4 color, float width);
Overlay facet_wire_overlay(const FacetSet& f, OverlayKind kind, glm::vec4 color, float width);

// Replaces the overlays of kind `kind` in `list` with `o`.
void set_overlay(std::vector<Overlay>& list, Overlay o);
void clear_overlay(std::vector<Overlay>& list, OverlayKind kind);

}  // namespace slv::scene
