#include "scene/mesh_node.h"

#include <algorithm>
#include <chrono>

#include "quadedge/traverse.h"
#include "scene/facet_buffers.h"
#include "scene/fields.h"
#include "scene/mesh_output.h"
#include "scene/object_node.h"

namespace slv::scene {

MeshNode::MeshNode(const slf::Statement& st, Diagnostics& d)
    : GeometryNode(NodeKind::Mesh, st.keyword, st.id, st.loc) {
  read_common_fields(st, common);
  std::map<std::string, uint32_t> index;
  // Properties first: vertices and edges may name them before their definition.
  for (const slf::Statement& c : st.children) {
    if (c.keyword == "vertexproperty") vertex_type[c.id] = read_scalar(c, "type", 0.0);
    if (c.keyword == "edgeproperty") edge_sharpness[c.id] = read_scalar(c, "sharpness", 0.0);
  }
  for (const slf::Statement& c : st.children) {
    if (c.keyword == "vertex") {
      Vertex v;
      v.id = c.id;
      v.loc = c.loc;
      if (!c.positional.empty())
        v.xyz = make_coordinate_slots(c.positional[0].elems, "mesh " + st.id + ", vertex " + c.id, d);
      while (v.xyz.size() < 3) v.xyz.push_back(make_number_slot(0.0));
      v.xyz.resize(3);
      if (c.field("normal")) v.normal = read_vec(c, "normal", 3, {0, 0, 1});
      if (c.field("texture")) v.texture = read_vec(c, "texture", 3, {0, 0, 0});
      v.property = read_word(c, "vertexproperty");
      if (!v.property.empty() && !vertex_type.count(v.property))
        d.error_once(c.loc, "mesh " + id() + ": vertex " + v.id + " names unknown vertexproperty '" +
                           v.property + "'");
      if (!index.emplace(v.id, static_cast<uint32_t>(vertices.size())).second)
        d.error_once(c.loc, "mesh " + id() + ": vertex '" + v.id + "' defined twice");
      vertices.push_back(std::move(v));
    }
  }
  for (const slf::Statement& c : st.children) {
    if (c.keyword == "facet") {
      std::vector<uint32_t> loop;
      bool ok = true;
      if (!c.positional.empty())
        for (const std::string& vid : list_words(c.positional[0])) {
          auto it = index.find(vid);
          if (it == index.end()) {
            d.error_once(c.loc, "mesh " + id() + ": facet " + c.id + " names unknown vertex '" + vid + "'");
            ok = false;
          } else {
            loop.push_back(it->second);
          }
        }
      if (ok) {
        facets.push_back(std::move(loop));
        facet_ids.push_back(c.id);
      }
    } else if (c.keyword == "edge") {
      Edge e;
      e.id = c.id;
      e.loc = c.loc;
      if (!c.positional.empty() && c.positional[0].elems.size() == 2) {
        e.v0 = c.positional[0].elems[0].text;
        e.v1 = c.positional[0].elems[1].text;
      }
      e.property = read_word(c, "edgeproperty");
      if (!e.property.empty() && !edge_sharpness.count(e.property))
        d.error_once(c.loc, "mesh " + id() + ": edge " + e.id + " names unknown edgeproperty '" +
                           e.property + "'");
      for (const std::string& vid : {e.v0, e.v1})
        if (!index.count(vid))
          d.error_once(c.loc, "mesh " + id() + ": edge " + e.id + " names unknown vertex '" + vid + "'");
      edges.push_back(std::move(e));
    }
  }
}

void MeshNode::collect_slots(SlotTable& t) {
  GeometryNode::collect_slots(t);
  for (Vertex& v : vertices) {
    for (Slot& s : v.xyz) t.add(&s);
    for (Slot& s : v.normal) t.add(&s);
  }
  for (auto& [k, s] : vertex_type) t.add(&s);
  for (auto& [k, s] : edge_sharpness) t.add(&s);
}

uint64_t MeshNode::positions_version() const {
  uint64_t h = 3;
  for (const Vertex& v : vertices)
    for (const Slot& s : v.xyz) h = mix(h, s.version);
  return h;
}

uint64_t MeshNode::tags_version() const {
  uint64_t h = 5;
  for (const auto& [k, s] : vertex_type) h = mix(h, s.version);
  for (const auto& [k, s] : edge_sharpness) h = mix(h, s.version);
  return h;
}

void MeshNode::build(Diagnostics& d) {
  qe::PolygonSoup soup;
  for (const Vertex& v : vertices)
    soup.positions.emplace_back(v.xyz[0].number, v.xyz[1].number, v.xyz[2].number);
  for (const auto& f : facets) soup.add_facet(f.data(), f.size());
  bool normals = std::all_of(vertices.begin(), vertices.end(), [](const Vertex& v) { return !v.normal.empty(); });
  if (normals && !vertices.empty())
    for (const Vertex& v : vertices)
      soup.normals.emplace_back(v.normal[0].number, v.normal[1].number, v.normal[2].number);
  report_ = qe::build_mesh(soup, mesh_);
  built_ = true;
  std::string what = "mesh " + id();
  for (uint32_t f : report_.degenerate_facets)
    d.warning(loc(), what + ": facet " + facet_ids[f] + " is degenerate and was dropped");
  for (uint32_t f : report_.flipped_facets)
    d.warning(loc(), what + ": facet " + facet_ids[f] + " was reversed to agree with its neighbours");
  for (const qe::NonManifoldEdge& e : report_.nonmanifold_edges)
    d.warning(loc(), what + ": edge (" + vertices[e.v0].id + " " + vertices[e.v1].id + ") is shared by " +
                         std::to_string(e.facets.size()) + " facets; the extra ones were detached");
  // Tag the edges: an `edge` that is not an edge of the mesh is a diagnostic.
  tagged_edges_.clear();
  std::map<std::string, uint32_t> index;
  for (uint32_t i = 0; i < vertices.size(); ++i) index[vertices[i].id] = i;
  for (const Edge& e : edges) {
    qe::QEdge q = qe::kNone;
    auto a = index.find(e.v0), b = index.find(e.v1);
    if (a != index.end() && b != index.end()) q = qe::find_edge(mesh_, a->second, b->second);
    if (q == qe::kNone && a != index.end() && b != index.end())
      d.error_once(e.loc, what + ": edge " + e.id + " (" + e.v0 + " " + e.v1 + ") is not an edge of the mesh");
    tagged_edges_.push_back(q);
  }
  ++stats_.topology_builds;
}

void MeshNode::apply_tags(Diagnostics*) {
  mesh_.vertex_corner.assign(mesh_.vertex_count(), 0);
  for (uint32_t i = 0; i < vertices.size() && i < mesh_.vertex_count(); ++i) {
    auto it = vertex_type.find(vertices[i].property);
    if (it != vertex_type.end() && it->second.as_int() == 1) mesh_.vertex_corner[i] = 1;
  }
  // Copies of split bow-tie vertices inherit their source's tag.
  for (size_t k = 0; k < report_.vertex_source.size(); ++k) {
    size_t v = vertices.size() + k;
    if (v < mesh_.vertex_corner.size()) mesh_.vertex_corner[v] = mesh_.vertex_corner[report_.vertex_source[k]];
  }
  mesh_.edge_sharpness.assign(mesh_.edge_capacity(), 0.0f);
  for (size_t i = 0; i < edges.size(); ++i) {
    if (tagged_edges_[i] == qe::kNone) continue;
    auto it = edge_sharpness.find(edges[i].property);
    float s = it == edge_sharpness.end() ? 0.0f : static_cast<float>(it->second.number);
    mesh_.edge_sharpness[qe::edge_of(tagged_edges_[i])] = s < 0.0f ? 0.0f : s;
  }
}

void MeshNode::refresh(RefreshContext& ctx) {
  auto t0 = std::chrono::steady_clock::now();
  bool work = false;
  if (!built_) {
    build(ctx.diags());
    apply_tags(&ctx.diags());
    pos_sig_ = positions_version();
    tag_sig_ = tags_version();
    out_.facets = qe::mesh_to_soup(mesh_);
    build_buffers(out_.facets, out_.buffers);
    ++out_.topology_version;
    ++out_.geometry_version;
    set_overlay(out_.overlays, boundary_overlay(mesh_));
    // Open patches are legal in a mesh (seed); say so only under -v.
    if (report_.boundary_edges > 0 && ctx.diags().once("boundary:" + id()))
      ctx.diags().note(loc(), "mesh " + id() + ": " + std::to_string(report_.boundary_edges) +
                                  " boundary edges (an open surface)");
    work = true;
  }
  uint64_t ts = tags_version();
  if (ts != tag_sig_) {
    apply_tags(nullptr);
    out_.facets = qe::mesh_to_soup(mesh_);
    ++out_.topology_version;  // sharpness is topology for a subdivision above
    tag_sig_ = ts;
    work = true;
  }
  uint64_t ps = positions_version();
  if (ps != pos_sig_) {
    for (uint32_t i = 0; i < vertices.size() && i < mesh_.vertex_count(); ++i)
      mesh_.position[i] = {vertices[i].xyz[0].number, vertices[i].xyz[1].number, vertices[i].xyz[2].number};
    for (size_t k = 0; k < report_.vertex_source.size(); ++k)
      mesh_.position[vertices.size() + k] = mesh_.position[report_.vertex_source[k]];
    out_.facets.positions = mesh_.position;
    update_buffer_positions(out_.facets, out_.buffers);
    set_overlay(out_.overlays, boundary_overlay(mesh_));
    ++out_.geometry_version;
    ++stats_.geometry_updates;
    pos_sig_ = ps;
    work = true;
  }
  if (work) {
    uint64_t builds = stats_.topology_builds, updates = stats_.geometry_updates;
    mesh_stats(mesh_, stats_);
    stats_.topology_builds = builds;
    stats_.geometry_updates = updates;
    stats_.eval_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
}

}  // namespace slv::scene
