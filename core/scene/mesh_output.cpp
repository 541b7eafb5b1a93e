#include "scene/mesh_output.h"

#include <algorithm>
#include <set>

#include "quadedge/checks.h"
#include "quadedge/traverse.h"

namespace slv::scene {

void MeshPublisher::publish(const qe::Mesh& m, GeometryOutput& out, NodeStats& stats, bool topology_changed) {
  if (topology_changed || !tess_.update_positions(m, out.buffers)) {
    tess_.build(m, out.buffers);
    out.facets = qe::mesh_to_soup(m);
    ++out.topology_version;
  } else {
    out.facets.positions = m.position;
  }
  ++out.geometry_version;
  uint64_t builds = stats.topology_builds, updates = stats.geometry_updates;
  mesh_stats(m, stats);
  stats.topology_builds = builds;
  stats.geometry_updates = updates;
}

Overlay sites_overlay(const std::vector<glm::dvec3>& points) {
  Overlay o;
  o.kind = OverlayKind::Sites;
  o.points.color = glm::vec4(1.0f, 0.35f, 0.1f, 1.0f);
  o.points.size_px = 7.0f;
  for (const glm::dvec3& p : points) o.points.points.push_back(glm::vec3(p));
  return o;
}

void report_messages(Diagnostics& d, const Node& node, const std::vector<std::string>& warnings,
                     const std::vector<std::string>& errors) {
  const std::string who = node.keyword() + " " + node.id();
  for (const std::string& m : warnings)
    if (d.once(who + ":" + m)) d.warning(node.loc(), who + ": " + m);
  for (const std::string& m : errors)
    if (d.once(who + ":" + m)) d.error(node.loc(), who + ": " + m);
}

void mesh_stats(const qe::Mesh& m, NodeStats& s) {
  qe::Topology t = qe::topology(m);
  s.vertices = t.vertices;
  s.edges = t.edges;
  s.facets = t.facets;
  s.boundary_edges = t.boundary_edges;
  s.genus = t.boundary_edges == 0 ? t.genus : -1;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& p : m.position) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (m.position.empty()) lo = hi = glm::dvec3(0.0);
  s.bbox_min = lo;
  s.bbox_max = hi;
}

Overlay boundary_overlay(const qe::Mesh& m) { return boundary_overlay(m, boundary_edge_list(m)); }

std::vector<qe::Index> boundary_edge_list(const qe::Mesh& m) {
  std::vector<qe::Index> edges;
  qe::for_each_live_edge(m, [&](qe::Index ed) {
    if (m.is_boundary_edge(ed)) edges.push_back(ed);
  });
  return edges;
}

Overlay boundary_overlay(const qe::Mesh& m, const std::vector<qe::Index>& edges) {
  Overlay o;
  o.kind = OverlayKind::Boundary;
  o.lines.color = glm::vec4(1.0f, 0.05f, 0.05f, 1.0f);
  o.lines.width_px = 2.5f;
  o.lines.on_top = false;
  o.lines.points.reserve(2 * edges.size());
  for (qe::Index ed : edges) {
    if (!m.edge_alive(ed)) continue;
    const qe::QEdge e = qe::primal(ed);
    o.lines.points.push_back(glm::vec3(m.position[m.org(e)]));
    o.lines.points.push_back(glm::vec3(m.position[m.dest(e)]));
  }
  return o;
}

Overlay wire_overlay(const qe::Mesh& m, OverlayKind kind, glm::vec4 color, float width) {
  Overlay o;
  o.kind = kind;
  o.lines.color = color;
  o.lines.width_px = width;
  qe::for_each_live_edge(m, [&](qe::Index ed) {
    qe::QEdge e = qe::primal(ed);
    o.lines.points.push_back(glm::vec3(m.position[m.org(e)]));
    o.lines.points.push_back(glm::vec3(m.position[m.dest(e)]));
  });
  return o;
}

Overlay facet_wire_overlay(const FacetSet& f, OverlayKind kind, glm::vec4 color, float width) {
  Overlay o;
  o.kind = kind;
  o.lines.color = color;
  o.lines.width_px = width;
  std::set<std::pair<uint32_t, uint32_t>> seen;
  for (size_t fi = 0; fi + 1 < f.facet_start.size(); ++fi) {
    uint32_t b = f.facet_start[fi], k = f.facet_start[fi + 1] - b;
    for (uint32_t j = 0; j < k; ++j) {
      uint32_t a = f.facet_vertices[b + j], c = f.facet_vertices[b + (j + 1) % k];
      if (!seen.emplace(std::min(a, c), std::max(a, c)).second) continue;
      o.lines.points.push_back(glm::vec3(f.positions[a]));
      o.lines.points.push_back(glm::vec3(f.positions[c]));
    }
  }
  return o;
}

void set_extra(NodeStats& stats, const std::string& key, double value) {
  for (auto& [k, v] : stats.extra)
    if (k == key) {
      v = value;
      return;
    }
  stats.extra.emplace_back(key, value);
}

void set_overlay(std::vector<Overlay>& list, Overlay o) {
  clear_overlay(list, o.kind);
  list.push_back(std::move(o));
}

void clear_overlay(std::vector<Overlay>& list, OverlayKind kind) {
  std::erase_if(list, [&](const Overlay& x) { return x.kind == kind; });
}

}  // namespace slv::scene
