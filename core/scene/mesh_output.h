// What every mesh-family node does with its quad-edge result: publish it as a
// FacetSet (for containers), draw buffers, stats, and the standard overlays
// (the yellow control mesh, the red boundary highlight).
#pragma once

#include "draw/tessellate.h"
#include "quadedge/mesh.h"
#include "scene/node.h"

namespace slv::scene {

// Counts and topology of `m` into `stats` (vertices, edges, facets, boundary edges,
// genus, bbox).
void mesh_stats(const qe::Mesh& m, NodeStats& stats);

// Boundary edges as red lines, depth-tested (drawn where the boundary is visible on
// the surface, not through the model); edges as a yellow wireframe. The edge list
// form is for nodes that keep it between position updates (boundary_edge_list once
// per topology).
Overlay boundary_overlay(const qe::Mesh& m);
std::vector<qe::Index> boundary_edge_list(const qe::Mesh& m);
Overlay boundary_overlay(const qe::Mesh& m, const std::vector<qe::Index>& edges);
Overlay wire_overlay(const qe::Mesh& m, OverlayKind kind, glm::vec4 color, float width);
Overlay facet_wire_overlay(const FacetSet& f, OverlayKind kind, glm::vec4 color, float width);

// Publishes a node's result mesh: soup for containers, draw buffers (index buffers
// kept when only positions changed), counts in the stats.
class MeshPublisher {
 public:
  void publish(const qe::Mesh& m, GeometryOutput& out, NodeStats& stats, bool topology_changed);

 private:
  draw::Tessellator tess_;
};

// The sites a node draws (terrain and generalface vertices), as orange dots.
Overlay sites_overlay(const std::vector<glm::dvec3>& points);

// An algorithm's warnings and errors, each reported once, at the node: "terrain T: ...".
void report_messages(Diagnostics& d, const Node& node, const std::vector<std::string>& warnings,
                     const std::vector<std::string>& errors);

// Sets a node-specific counter in stats.extra (added the first time).
void set_extra(NodeStats& stats, const std::string& key, double value);

// Replaces the overlays of kind `kind` in `list` with `o`.
void set_overlay(std::vector<Overlay>& list, Overlay o);
void clear_overlay(std::vector<Overlay>& list, OverlayKind kind);

}  // namespace slv::scene
