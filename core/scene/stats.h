// Scene-level reports: the `--stats` JSON, node export and import.
#pragma once

#include <string>

#include "quadedge/builder.h"
#include "scene/scene.h"

namespace slv::scene {

struct RunInfo {
  long frames = 0;
  double frame_ms = 0.0;  // mean wall time per frame
};

// JSON: {"frames":..,"frame_ms":..,"nodes":{id:{type,vertices,edges,facets,
// boundary_edges,bbox,topology_builds,geometry_updates,eval_ms,...}},"diagnostics":[..]}
std::string stats_json(const Scene& scene, const Diagnostics& diags, const RunInfo& run);

// A geometry node's evaluated facets as a polygon soup in its own frame.
bool node_soup(const GeometryNode& node, qe::PolygonSoup& soup);
// Writes a node's evaluated mesh; the format follows the extension.
bool export_node(const Scene& scene, const std::string& id, const std::string& path, std::string* error);
// Reads a mesh file into a new object node `id` (parselib's CreateSTLObject).
bool import_object(Scene& scene, const std::string& id, const std::string& path, std::string* error);
// A soup already read (its edge tags and corners kept) as a new object node `id`.
void import_soup(Scene& scene, const std::string& id, qe::PolygonSoup soup);

}  // namespace slv::scene
