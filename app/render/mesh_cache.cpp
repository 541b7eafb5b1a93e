#include "render/mesh_cache.h"

#include <vector>

#include <glm/geometric.hpp>

namespace slv::render {
namespace {

template <class T>
void upload(GLenum target, GLuint buf, const std::vector<T>& data, size_t old_count) {
  glBindBuffer(target, buf);
  GLsizeiptr bytes = static_cast<GLsizeiptr>(data.size() * sizeof(T));
  if (data.size() == old_count && bytes > 0)
    glBufferSubData(target, 0, bytes, data.data());  // same size: no reallocation
  else
    glBufferData(target, bytes, bytes ? data.data() : nullptr, GL_DYNAMIC_DRAW);
}

// Indices out of range would make the GPU read past the buffers, and a broken mesh
// must not crash the viewer. Bad triangles become degenerate (all index 0, which
// rasterises nothing) so that batch ranges keep their meaning; bad edges are dropped.
std::vector<uint32_t> checked_indices(const std::vector<uint32_t>& idx, size_t per_prim,
                                      size_t vertex_count, bool keep_slots) {
  std::vector<uint32_t> out;
  out.reserve(idx.size());
  for (size_t i = 0; i + per_prim <= idx.size(); i += per_prim) {
    bool ok = true;
    for (size_t k = 0; k < per_prim; ++k) ok = ok && idx[i + k] < vertex_count;
    if (ok)
      out.insert(out.end(), idx.begin() + i, idx.begin() + i + per_prim);
    else if (keep_slots)
      out.insert(out.end(), per_prim, 0u);
  }
  return out;
}

// An optional per-vertex attribute of the bound VAO: uploaded and enabled when the
// mesh has one value per vertex, else disabled (the renderer then sets a constant).
// Returns whether it is present; `had` says whether the buffer held one before.
template <class T>
bool vertex_attribute(GLuint index, GLuint vbo, const std::vector<T>& data, size_t vertices, bool had,
                      size_t old_count, GLint components) {
  const bool present = data.size() == vertices && vertices > 0;
  if (present) {
    upload(GL_ARRAY_BUFFER, vbo, data, had ? old_count : 0);
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  } else {
    glDisableVertexAttribArray(index);
  }
  return present;
}

}  // namespace

MeshCache::~MeshCache() { clear(); }

void MeshCache::release(GpuMesh& g) {
  if (!glDeleteBuffers) return;  // GL already gone
  GLuint bufs[] = {g.vbo_pos, g.vbo_nrm, g.vbo_col, g.vbo_uv, g.ebo_tri, g.ebo_edge, g.tbo_facet};
  glDeleteBuffers(7, bufs);
  if (g.tex_facet) glDeleteTextures(1, &g.tex_facet);
  GLuint vaos[] = {g.vao_tri, g.vao_edge};
  glDeleteVertexArrays(2, vaos);
  g = GpuMesh{};
}

void MeshCache::clear() {
  for (auto& [id, g] : entries_) release(g);
  entries_.clear();
}

// id 0 means "not assigned": fall back to the object's address, which is at least
// stable for as long as the object lives.
uint64_t MeshCache::key(const scene::MeshBuffers& m) {
  return m.id ? m.id : (reinterpret_cast<uintptr_t>(&m) | (uint64_t{1} << 63));
}

GLuint MeshCache::facet_normals(const scene::MeshBuffers& m) {
  auto it = entries_.find(key(m));
  if (it == entries_.end() || m.facet_triangles.empty()) return 0;
  GpuMesh& g = it->second;
  const size_t tris = m.triangles.size() / 3;
  if (g.tex_facet && g.facet_geometry_version == m.geometry_version && g.facet_topology_version == m.topology_version)
    return g.tex_facet;
  // A facet's normal is the sum of its fan triangles' cross products (Newell's normal
  // of the polygon), the same for each of its triangles.
  facet_scratch_.assign(tris, glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));
  const size_t n = m.positions.size();
  size_t t = 0;
  for (uint32_t k : m.facet_triangles) {
    glm::vec3 sum(0.0f);
    for (uint32_t i = 0; i < k && t + i < tris; ++i) {
      const uint32_t* v = &m.triangles[3 * (t + i)];
      if (v[0] >= n || v[1] >= n || v[2] >= n) continue;
      sum += glm::cross(m.positions[v[1]] - m.positions[v[0]], m.positions[v[2]] - m.positions[v[0]]);
    }
    const float len = glm::length(sum);
    const glm::vec3 unit = len > 0 ? sum / len : glm::vec3(0.0f, 0.0f, 1.0f);
    for (uint32_t i = 0; i < k && t < tris; ++i) facet_scratch_[t++] = glm::vec4(unit, 0.0f);
  }
  if (!g.tbo_facet) {
    glGenBuffers(1, &g.tbo_facet);
    glGenTextures(1, &g.tex_facet);
  }
  glBindBuffer(GL_TEXTURE_BUFFER, g.tbo_facet);
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(tris * sizeof(glm::vec4)), facet_scratch_.data(),
               GL_DYNAMIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, g.tex_facet);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, g.tbo_facet);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  g.facet_geometry_version = m.geometry_version;
  g.facet_topology_version = m.topology_version;
  return g.tex_facet;
}

const GpuMesh& MeshCache::get(const scene::MeshBuffers& m, uint64_t frame) {
  auto [it, fresh] = entries_.try_emplace(key(m));
  GpuMesh& g = it->second;
  g.last_used = frame;
  if (fresh) {
    glGenVertexArrays(1, &g.vao_tri);
    glGenVertexArrays(1, &g.vao_edge);
    GLuint bufs[6];
    glGenBuffers(6, bufs);
    g.vbo_pos = bufs[0]; g.vbo_nrm = bufs[1]; g.vbo_col = bufs[2]; g.vbo_uv = bufs[3];
    g.ebo_tri = bufs[4]; g.ebo_edge = bufs[5];
    glBindVertexArray(g.vao_tri);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_pos);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo_tri);
    glBindVertexArray(g.vao_edge);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_pos);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo_edge);
    glBindVertexArray(0);
  }
  const size_t n = m.positions.size();
  const bool vertices_changed = fresh || g.geometry_version != m.geometry_version || g.vertex_count != n;
  const bool topology_changed = fresh || g.topology_version != m.topology_version || g.vertex_count != n;
  if (vertices_changed) {
    upload(GL_ARRAY_BUFFER, g.vbo_pos, m.positions, g.vertex_count);
    glBindVertexArray(g.vao_tri);
    g.has_normals = vertex_attribute(1, g.vbo_nrm, m.normals, n, g.has_normals, g.vertex_count, 3);
    g.has_colors = vertex_attribute(2, g.vbo_col, m.colors, n, g.has_colors, g.vertex_count, 4);
    glBindVertexArray(0);
    g.geometry_version = m.geometry_version;
    ++stats_.vertex_uploads;
  }
  if (topology_changed) {
    glBindVertexArray(g.vao_tri);
    g.has_texcoords = vertex_attribute(3, g.vbo_uv, m.texcoords, n, g.has_texcoords, g.vertex_count, 2);
    glBindVertexArray(0);
    std::vector<uint32_t> tri = checked_indices(m.triangles, 3, n, true);
    std::vector<uint32_t> edge = checked_indices(m.edges, 2, n, false);
    // Element buffers are bound through their VAO.
    glBindVertexArray(g.vao_tri);
    upload(GL_ELEMENT_ARRAY_BUFFER, g.ebo_tri, tri, g.triangle_index_count);
    glBindVertexArray(g.vao_edge);
    upload(GL_ELEMENT_ARRAY_BUFFER, g.ebo_edge, edge, g.edge_index_count);
    glBindVertexArray(0);
    g.triangle_index_count = tri.size();
    g.edge_index_count = edge.size();
    g.topology_version = m.topology_version;
    ++stats_.index_uploads;
  }
  g.vertex_count = n;
  return g;
}

void MeshCache::collect(uint64_t frame, uint64_t max_idle_frames) {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (frame - it->second.last_used > max_idle_frames) {
      release(it->second);
      it = entries_.erase(it);
      ++stats_.evictions;
    } else {
      ++it;
    }
  }
}

}  // namespace slv::render
