#include "scene/nodes/mesh.h"

#include <algorithm>

#include "draw/facet_buffers.h"
#include "quadedge/traverse.h"
#include "scene/fields.h"
#include "scene/mesh_output.h"

namespace slv::scene {

MeshNode::MeshNode(const slf::Statement& st, Diagnostics& d) : GeometryNode(NodeKind::Mesh, st, d) {
  const slf::StatementSpec& spec = *fields_.spec();
  const std::string what = "mesh " + id();
  std::map<std::string, uint32_t> index;
  // Properties first: vertices and edges may name them before their definition.
  for (const slf::Statement& c : st.children) {
    if (c.keyword == "vertexproperty")
      vertex_properties.insert_or_assign(c.id, FieldValues(*spec.child(c.keyword), c, what + ", vertexproperty " + c.id, d));
    if (c.keyword == "edgeproperty")
      edge_properties.insert_or_assign(c.id, FieldValues(*spec.child(c.keyword), c, what + ", edgeproperty " + c.id, d));
  }
  for (const slf::Statement& c : st.children) {
    if (c.keyword != "vertex") continue;
    Vertex v;
    v.id = c.id;
    v.loc = c.loc;
    if (!c.positional.empty()) v.xyz = make_coordinate_slots(c.positional[0].elems, what + ", vertex " + c.id, d);
    while (v.xyz.size() < 3) v.xyz.push_back(make_number_slot(0.0));
    v.xyz.resize(3);
    v.fields = FieldValues(*spec.child("vertex"), c, what + ", vertex " + c.id, d);
    v.property = v.fields.word("vertexproperty");
    if (!v.property.empty() && !vertex_properties.count(v.property))
      d.error_once(c.loc, what + ": vertex " + v.id + " names unknown vertexproperty '" + v.property + "'");
    if (!index.emplace(v.id, static_cast<uint32_t>(vertices.size())).second)
      d.error_once(c.loc, what + ": vertex '" + v.id + "' defined twice");
    vertices.push_back(std::move(v));
  }
  for (const slf::Statement& c : st.children) {
    if (c.keyword == "facet") {
      std::vector<uint32_t> loop;
      bool ok = true;
      if (!c.positional.empty())
        for (const std::string& vid : list_words(c.positional[0])) {
          auto it = index.find(vid);
          if (it == index.end()) {
            d.error_once(c.loc, what + ": facet " + c.id + " names unknown vertex '" + vid + "'");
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
      e.property = FieldValues(*spec.child("edge"), c, what + ", edge " + c.id, d).word("edgeproperty");
      if (!e.property.empty() && !edge_properties.count(e.property))
        d.error_once(c.loc, what + ": edge " + e.id + " names unknown edgeproperty '" + e.property + "'");
      for (const std::string& vid : {e.v0, e.v1})
        if (!index.count(vid)) d.error_once(c.loc, what + ": edge " + e.id + " names unknown vertex '" + vid + "'");
      edges.push_back(std::move(e));
    }
  }
}

void MeshNode::collect_slots(SlotTable& t) {
  GeometryNode::collect_slots(t);
  for (Vertex& v : vertices) {
    for (Slot& s : v.xyz) t.add(&s);
    v.fields.collect(t);
  }
  for (auto& [k, f] : vertex_properties) f.collect(t);
  for (auto& [k, f] : edge_properties) f.collect(t);
}

void MeshNode::add_inputs(RefreshContext&, InputSignatures& in) {
  for (const Vertex& v : vertices) {
    for (const Slot& s : v.xyz) in.geometry = mix(in.geometry, s.version);
    in.geometry = mix(in.geometry, v.fields.signature(slf::Role::Geometry));
    in.topology = mix(in.topology, v.fields.signature(slf::Role::Topology));  // its texture
  }
  for (const auto& [k, f] : vertex_properties) in.topology = mix(in.topology, f.signature(slf::Role::Topology));
  for (const auto& [k, f] : edge_properties) in.topology = mix(in.topology, f.signature(slf::Role::Topology));
}

void MeshNode::build(Diagnostics& d) {
  qe::PolygonSoup soup;
  for (const Vertex& v : vertices) soup.positions.emplace_back(v.xyz[0].number, v.xyz[1].number, v.xyz[2].number);
  for (const auto& f : facets) soup.add_facet(f.data(), f.size());
  bool normals = std::all_of(vertices.begin(), vertices.end(), [](const Vertex& v) { return v.has_normal(); });
  if (normals && !vertices.empty())
    for (const Vertex& v : vertices) {
      std::span<const Slot> n = v.fields.slots("normal");
      soup.normals.emplace_back(n[0].number, n[1].number, n[2].number);
    }
  // Texture coordinates come from the vertices (spec 6.5), when any vertex has one.
  if (std::any_of(vertices.begin(), vertices.end(), [](const Vertex& v) { return v.fields.written("texture"); }))
    for (const Vertex& v : vertices) soup.texcoords.push_back(texture_coordinate(v.fields.slots("texture")));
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
  // Open patches are legal in a mesh (seed); say so only under -v.
  if (report_.boundary_edges > 0 && d.once("boundary:" + id()))
    d.note(loc(), what + ": " + std::to_string(report_.boundary_edges) + " boundary edges (an open surface)");
}

void MeshNode::apply_tags() {
  mesh_.vertex_corner.assign(mesh_.vertex_count(), 0);
  for (uint32_t i = 0; i < vertices.size() && i < mesh_.vertex_count(); ++i) {
    auto it = vertex_properties.find(vertices[i].property);
    if (it != vertex_properties.end() && it->second.flag<slf::VertexType>("type") == slf::VertexType::Corner)
      mesh_.vertex_corner[i] = 1;
  }
  // Copies of split bow-tie vertices inherit their source's tag.
  for (size_t k = 0; k < report_.vertex_source.size(); ++k) {
    size_t v = vertices.size() + k;
    if (v < mesh_.vertex_corner.size()) mesh_.vertex_corner[v] = mesh_.vertex_corner[report_.vertex_source[k]];
  }
  mesh_.edge_sharpness.assign(mesh_.edge_capacity(), 0.0f);
  for (size_t i = 0; i < edges.size(); ++i) {
    if (tagged_edges_[i] == qe::kNone) continue;
    auto it = edge_properties.find(edges[i].property);
    float s = it == edge_properties.end() ? 0.0f : static_cast<float>(it->second.scalar("sharpness").number);
    mesh_.edge_sharpness[qe::edge_of(tagged_edges_[i])] = s < 0.0f ? 0.0f : s;
  }
}

void MeshNode::evaluate_topology(RefreshContext& ctx) {
  if (!built_) build(ctx.diags());
  else evaluate_geometry(ctx);  // vertices may have moved in the same frame
  apply_tags();
}

bool MeshNode::evaluate_geometry(RefreshContext&) {
  for (uint32_t i = 0; i < vertices.size() && i < mesh_.vertex_count(); ++i)
    mesh_.position[i] = {vertices[i].xyz[0].number, vertices[i].xyz[1].number, vertices[i].xyz[2].number};
  for (size_t k = 0; k < report_.vertex_source.size(); ++k)
    mesh_.position[vertices.size() + k] = mesh_.position[report_.vertex_source[k]];
  return false;
}

void MeshNode::publish(bool topology_changed) {
  if (topology_changed) {
    // Sharpness is topology for a subdivision above; the draw buffers do not show it.
    out_.facets = qe::mesh_to_soup(mesh_);
    draw::build_buffers(out_.facets, out_.buffers);
    ++out_.topology_version;
  } else {
    out_.facets.positions = mesh_.position;
    draw::update_buffer_positions(out_.facets, out_.buffers);
  }
  ++out_.geometry_version;
  set_overlay(out_.overlays, boundary_overlay(mesh_));
  uint64_t builds = stats_.topology_builds, updates = stats_.geometry_updates;
  mesh_stats(mesh_, stats_);
  stats_.topology_builds = builds;
  stats_.geometry_updates = updates;
}

}  // namespace slv::scene
