#include "scene/nodes/object.h"

#include <algorithm>
#include <unordered_map>

#include "draw/facet_buffers.h"
#include "scene/fields.h"
#include "scene/nodes/face.h"
#include "scene/nodes/point.h"
#include "scene/scene.h"

namespace slv::scene {

ObjectNode::ObjectNode(const slf::Statement& st, Diagnostics& d) : GeometryNode(NodeKind::Object, st, d) {
  if (!st.positional.empty()) face_ids = list_words(st.positional[0]);
}

void ObjectNode::resolve(Scene& s, Diagnostics& d) {
  if (imported_) return;
  faces.clear();
  for (const std::string& f : face_ids) {
    const FaceNode* fn = s.find_face(f);
    if (!fn) d.error_once(loc(), "object " + id() + ": unknown face '" + f + "'");
    else faces.push_back(fn);
  }
  resolved_ = true;
}

void ObjectNode::set_imported(FacetSet facets) {
  out_.facets = std::move(facets);
  imported_ = true;
}

void ObjectNode::add_inputs(RefreshContext& ctx, InputSignatures& in) {
  if (imported_) return;  // read once from the file
  if (!resolved_) resolve(ctx.scene(), ctx.diags());
  // Topology: which faces, over which points (changes only on resolve).
  for (const FaceNode* f : faces) {
    in.topology = mix(in.topology, reinterpret_cast<uintptr_t>(f));
    for (const PointNode* p : f->points)
      if (p) in.topology = mix(mix(in.topology, reinterpret_cast<uintptr_t>(p)), p->texture_version());
  }
  for (const PointNode* p : vertex_points_) in.geometry = mix(in.geometry, p->version());
}

void ObjectNode::evaluate_topology(RefreshContext& ctx) {
  if (imported_) return;
  FacetSet& fs = out_.facets;
  fs.clear();
  fs.facet_start.push_back(0);
  vertex_points_.clear();
  std::unordered_map<const PointNode*, uint32_t> index;
  for (const FaceNode* f : faces) {
    std::vector<uint32_t> loop;
    for (const PointNode* p : f->points) {
      if (!p) continue;
      auto [it, fresh] = index.emplace(p, static_cast<uint32_t>(vertex_points_.size()));
      if (fresh) vertex_points_.push_back(p);
      loop.push_back(it->second);
    }
    if (loop.size() < 3) continue;
    fs.facet_vertices.insert(fs.facet_vertices.end(), loop.begin(), loop.end());
    fs.facet_start.push_back(static_cast<uint32_t>(fs.facet_vertices.size()));
    fs.facet_surface.push_back(f->surface ? ctx.scene().surface_index(f->surface) : -1);
  }
  fs.positions.resize(vertex_points_.size());
  for (size_t i = 0; i < vertex_points_.size(); ++i) fs.positions[i] = vertex_points_[i]->position();
  // Texture coordinates come from the points (spec 3.2), when any point has one.
  fs.texcoords.clear();
  if (std::any_of(vertex_points_.begin(), vertex_points_.end(), [](const PointNode* p) { return p->has_texture(); }))
    for (const PointNode* p : vertex_points_) fs.texcoords.push_back(p->texture());
}

bool ObjectNode::evaluate_geometry(RefreshContext&) {
  for (size_t i = 0; i < vertex_points_.size(); ++i) out_.facets.positions[i] = vertex_points_[i]->position();
  return false;
}

void ObjectNode::publish(bool topology_changed) {
  if (topology_changed) {
    draw::build_buffers(out_.facets, out_.buffers);
    ++out_.topology_version;
  } else {
    draw::update_buffer_positions(out_.facets, out_.buffers);
  }
  ++out_.geometry_version;
  stats_.vertices = out_.facets.positions.size();
  stats_.facets = out_.facets.facet_count();
  stats_.edges = out_.buffers.edges.size() / 2;
  stats_.bbox_min = glm::dvec3(out_.buffers.bbox_min);
  stats_.bbox_max = glm::dvec3(out_.buffers.bbox_max);
}

}  // namespace slv::scene
