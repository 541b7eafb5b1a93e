// GPU copies of scene::MeshBuffers, keyed by MeshBuffers::id. Indices are uploaded
// again only when topology_version changes, vertex data only when geometry_version
// changes (texture coordinates with the indices: they change only with the topology); entries not used for `max_idle_frames` frames are freed. This is what
// makes a slider drag that only moves vertices cost one glBufferSubData per buffer.
#pragma once

#include <glad/gl.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/vec4.hpp>

#include "scene/draw_list.h"

namespace slv::render {

struct GpuMesh {
  GLuint vao_tri = 0;   // positions, normals, colours + triangle indices
  GLuint vao_edge = 0;  // positions + edge indices
  GLuint vbo_pos = 0, vbo_nrm = 0, vbo_col = 0, vbo_uv = 0, ebo_tri = 0, ebo_edge = 0;
  uint64_t topology_version = 0, geometry_version = 0;
  size_t vertex_count = 0, triangle_index_count = 0, edge_index_count = 0;
  bool has_normals = false, has_colors = false, has_texcoords = false;
  // FLAT shading's facet normals, one per triangle, in a buffer texture (made on first
  // FLAT use, refreshed when the geometry changes): the fragment stage reads its
  // triangle's by gl_PrimitiveID.
  GLuint tbo_facet = 0, tex_facet = 0;
  uint64_t facet_geometry_version = 0, facet_topology_version = 0;
  uint64_t last_used = 0;
};

struct CacheStats {
  uint64_t vertex_uploads = 0, index_uploads = 0, evictions = 0;
};

class MeshCache {
 public:
  ~MeshCache();
  // The GPU copy of `m`, uploaded or refreshed as needed, marked used in `frame`.
  const GpuMesh& get(const scene::MeshBuffers& m, uint64_t frame);
  // The buffer texture of m's per-triangle facet normals (m must have been get() this
  // frame), or 0 when m does not say which triangles make a facet.
  GLuint facet_normals(const scene::MeshBuffers& m);
  // Frees entries idle for more than max_idle_frames.
  void collect(uint64_t frame, uint64_t max_idle_frames);
  void clear();
  size_t size() const { return entries_.size(); }
  const CacheStats& stats() const { return stats_; }

 private:
  static void release(GpuMesh& g);
  static uint64_t key(const scene::MeshBuffers& m);
  std::vector<glm::vec4> facet_scratch_;  // RGBA32F: core 3.3 buffer textures have no RGB32F
  std::unordered_map<uint64_t, GpuMesh> entries_;
  CacheStats stats_;
};

}  // namespace slv::render
