#include "scene/stats.h"

#include <charconv>
#include <cmath>

#include "io/mesh_io.h"
#include "scene/nodes/object.h"

namespace slv::scene {

namespace {

std::string json_string(std::string_view s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string stats_json(const Scene& scene, const Diagnostics& diags, const RunInfo& run) {
  std::string o = "{\n  \"frames\": " + std::to_string(run.frames) + ",\n  \"frame_ms\": " +
                  num(run.frame_ms) + ",\n  \"nodes\": {";
  bool first = true;
  for (Node* n : scene.nodes()) {
    if (!n->is_geometry() || n->id().empty()) continue;
    const NodeStats& s = static_cast<GeometryNode*>(n)->stats();
    o += first ? "\n" : ",\n";
    first = false;
    o += "    " + json_string(n->id()) + ": {\"type\": " + json_string(n->keyword()) +
         ", \"vertices\": " + std::to_string(s.vertices) + ", \"edges\": " + std::to_string(s.edges) +
         ", \"facets\": " + std::to_string(s.facets) + ", \"boundary_edges\": " +
         std::to_string(s.boundary_edges);
    if (s.genus >= 0) o += ", \"genus\": " + std::to_string(s.genus);
    o += ", \"bbox\": [[" + num(s.bbox_min.x) + ", " + num(s.bbox_min.y) + ", " + num(s.bbox_min.z) +
         "], [" + num(s.bbox_max.x) + ", " + num(s.bbox_max.y) + ", " + num(s.bbox_max.z) + "]]";
    o += ", \"topology_builds\": " + std::to_string(s.topology_builds) +
         ", \"geometry_updates\": " + std::to_string(s.geometry_updates) + ", \"eval_ms\": " + num(s.eval_ms);
    for (const auto& [k, v] : s.extra) o += ", " + json_string(k) + ": " + num(v);
    o += "}";
  }
  o += "\n  },\n  \"diagnostics\": [";
  first = true;
  static const char* sev[] = {"note", "warning", "error"};
  for (const Diagnostic& d : diags.all()) {
    o += first ? "\n" : ",\n";
    first = false;
    o += "    {\"severity\": \"" + std::string(sev[static_cast<int>(d.severity)]) +
         "\", \"location\": " + json_string(diags.format_location(d.loc)) +
         ", \"message\": " + json_string(d.message) + "}";
  }
  o += "\n  ],\n  \"errors\": " + std::to_string(diags.error_count()) +
       ",\n  \"warnings\": " + std::to_string(diags.warning_count()) + "\n}\n";
  return o;
}

bool node_soup(const GeometryNode& node, qe::PolygonSoup& soup) {
  soup = node.output().facets;
  return soup.facet_count() > 0;
}

bool export_node(const Scene& scene, const std::string& id, const std::string& path, std::string* error) {
  GeometryNode* g = scene.find_geometry(id);
  if (!g) {
    if (error) *error = "no geometry node named '" + id + "'";
    return false;
  }
  if (io::format_from_path(path) == io::Format::Unknown) {
    if (error) *error = "unknown file type '" + path + "' (use .obj, .ply, .off or .stl)";
    return false;
  }
  if (g->unfinished()) {
    if (error) *error = g->keyword() + " " + id + ": its last evaluation did not finish (cancelled or failed); change one of its inputs to evaluate it again";
    return false;
  }
  if (const qe::Mesh* m = g->mesh()) return io::write_mesh(*m, path, error);
  qe::PolygonSoup soup;
  if (!node_soup(*g, soup)) {
    if (error) *error = g->keyword() + " " + id + " has no facets to export";
    return false;
  }
  return io::write_soup(soup, path, error);
}

bool import_object(Scene& scene, const std::string& id, const std::string& path, std::string* error) {
  qe::PolygonSoup soup;
  if (!io::read_soup(path, soup, error)) return false;
  import_soup(scene, id, std::move(soup));
  return true;
}

void import_soup(Scene& scene, const std::string& id, qe::PolygonSoup soup) {
  slf::Statement st;
  st.keyword = "object";
  st.id = id;
  auto node = std::make_unique<ObjectNode>(st, scene.diags());
  if (soup.facet_surface.size() != soup.facet_count()) soup.facet_surface.assign(soup.facet_count(), -1);
  node->set_imported(std::move(soup));
  scene.adopt(std::move(node), st);
}

}  // namespace slv::scene
