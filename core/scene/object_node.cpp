#include "scene/object_node.h"

#include <chrono>
#include <unordered_map>

#include "scene/facet_buffers.h"
#include "scene/fields.h"
#include "scene/scene.h"

namespace slv::scene {

void read_common_fields(const slf::Statement& st, CommonFields& c) {
  c.solid = read_scalar(st, "solid", 0.0);      // SLF_SOLID
  c.surface = read_word_slot(st, "surface");    // SLF_INHERIT
  c.shading = read_scalar(st, "shading", 0.0);  // SLF_INHERIT
  c.lod = read_scalar(st, "lod", 3.0);          // SLF_FULL
  c.ribbegin = read_word(st, "ribbegin");
  c.ribend = read_word(st, "ribend");
  if (const slf::Field* f = st.field("texture")) c.texture = field_slots(*f);
}

ObjectNode::ObjectNode(const slf::Statement& st, Diagnostics&)
    : GeometryNode(NodeKind::Object, st.keyword, st.id, st.loc) {
  read_common_fields(st, common);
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
  topo_sig_ = 0;  // force a rebuild: the faces may have changed
}

void ObjectNode::build_topology(Scene& s) {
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
    fs.facet_surface.push_back(f->surface ? s.surface_index(f->surface) : -1);
  }
  fs.positions.resize(vertex_points_.size());
  for (size_t i = 0; i < vertex_points_.size(); ++i) fs.positions[i] = vertex_points_[i]->position();
}

void ObjectNode::set_imported(FacetSet facets) {
  out_.facets = std::move(facets);
  imported_ = true;
}

void ObjectNode::refresh(RefreshContext& ctx) {
  if (imported_) {
    if (out_.topology_version == 0) {
      build_buffers(out_.facets, out_.buffers);
      out_.topology_version = out_.geometry_version = 1;
      stats_.topology_builds = 1;
      stats_.vertices = out_.facets.positions.size();
      stats_.facets = out_.facets.facet_count();
      stats_.edges = out_.buffers.edges.size() / 2;
      stats_.bbox_min = glm::dvec3(out_.buffers.bbox_min);
      stats_.bbox_max = glm::dvec3(out_.buffers.bbox_max);
    }
    return;
  }
  if (!resolved_) resolve(ctx.scene(), ctx.diags());
  // Topology: the identity of faces and points (changes only on resolve).
  uint64_t tsig = 1;
  for (const FaceNode* f : faces) {
    tsig = mix(tsig, reinterpret_cast<uintptr_t>(f));
    for (const PointNode* p : f->points) tsig = mix(tsig, reinterpret_cast<uintptr_t>(p));
  }
  auto t0 = std::chrono::steady_clock::now();
  bool work = false;
  if (tsig != topo_sig_) {
    build_topology(ctx.scene());
    build_buffers(out_.facets, out_.buffers);
    topo_sig_ = tsig;
    ++out_.topology_version;
    ++out_.geometry_version;
    ++stats_.topology_builds;
    geom_sig_ = 0;
    work = true;
  }
  uint64_t gsig = 1;
  for (const PointNode* p : vertex_points_) gsig = mix(gsig, p->version());
  if (gsig != geom_sig_) {
    if (!work) {
      for (size_t i = 0; i < vertex_points_.size(); ++i)
        out_.facets.positions[i] = vertex_points_[i]->position();
      update_buffer_positions(out_.facets, out_.buffers);
      ++out_.geometry_version;
      ++stats_.geometry_updates;
      work = true;
    }
    geom_sig_ = gsig;
  }
  if (work) {
    stats_.eval_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    stats_.vertices = out_.facets.positions.size();
    stats_.facets = out_.facets.facet_count();
    stats_.edges = out_.buffers.edges.size() / 2;
    stats_.bbox_min = glm::dvec3(out_.buffers.bbox_min);
    stats_.bbox_max = glm::dvec3(out_.buffers.bbox_max);
  }
}

}  // namespace slv::scene
