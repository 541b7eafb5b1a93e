#include "draw/facet_buffers.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>

#include <glm/geometric.hpp>

namespace slv::draw {

uint64_t new_buffer_id() {
  static std::atomic<uint64_t> next{1};
  return next++;
}

static void compute_positions_normals(const FacetSet& f, MeshBuffers& out) {
  size_t n = f.positions.size();
  out.positions.resize(n);
  out.normals.assign(n, glm::vec3(0.0f));
  glm::dvec3 lo(1e300), hi(-1e300);
  for (size_t i = 0; i < n; ++i) {
    out.positions[i] = glm::vec3(f.positions[i]);
    lo = glm::min(lo, f.positions[i]);
    hi = glm::max(hi, f.positions[i]);
  }
  if (n == 0) lo = hi = glm::dvec3(0.0);
  out.bbox_min = glm::vec3(lo);
  out.bbox_max = glm::vec3(hi);
  std::vector<glm::dvec3> acc(n, glm::dvec3(0.0));
  for (size_t fi = 0; fi + 1 < f.facet_start.size(); ++fi) {
    uint32_t b = f.facet_start[fi], e = f.facet_start[fi + 1];
    uint32_t k = e - b;
    if (k < 3) continue;
    for (uint32_t j = 0; j < k; ++j) {
      uint32_t ip = f.facet_vertices[b + (j + k - 1) % k], ic = f.facet_vertices[b + j],
               in = f.facet_vertices[b + (j + 1) % k];
      glm::dvec3 e1 = f.positions[in] - f.positions[ic], e0 = f.positions[ip] - f.positions[ic];
      glm::dvec3 c = glm::cross(e1, e0);
      double cl = glm::length(c), l0 = glm::length(e0), l1 = glm::length(e1);
      if (cl <= 0.0 || l0 <= 0.0 || l1 <= 0.0) continue;
      double angle = std::atan2(cl, glm::dot(e0, e1));
      acc[ic] += c / cl * angle;  // angle-weighted facet normal
    }
  }
  for (size_t i = 0; i < n; ++i) {
    double l = glm::length(acc[i]);
    out.normals[i] = l > 0.0 ? glm::vec3(acc[i] / l) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

void build_buffers(const FacetSet& f, MeshBuffers& out) {
  if (out.id == 0) out.id = new_buffer_id();
  compute_positions_normals(f, out);
  out.triangles.clear();
  out.edges.clear();
  out.batches.clear();
  out.facet_triangles.clear();
  std::set<std::pair<uint32_t, uint32_t>> seen;
  int current = -2;
  for (size_t fi = 0; fi + 1 < f.facet_start.size(); ++fi) {
    uint32_t b = f.facet_start[fi], e = f.facet_start[fi + 1];
    uint32_t k = e - b;
    int surf = fi < f.facet_surface.size() ? f.facet_surface[fi] : -1;
    if (k >= 3) {
      if (surf != current) {
        MeshBuffers::Batch batch;
        batch.first_triangle = static_cast<uint32_t>(out.triangles.size() / 3);
        batch.surface = surf;
        out.batches.push_back(batch);
        current = surf;
      }
      for (uint32_t j = 1; j + 1 < k; ++j) {  // fan: facets are convex in SLIDE
        out.triangles.push_back(f.facet_vertices[b]);
        out.triangles.push_back(f.facet_vertices[b + j]);
        out.triangles.push_back(f.facet_vertices[b + j + 1]);
        out.batches.back().triangle_count += 1;
      }
      out.facet_triangles.push_back(k - 2);
    }
    for (uint32_t j = 0; j < k; ++j) {
      uint32_t a = f.facet_vertices[b + j], c = f.facet_vertices[b + (j + 1) % k];
      if (a == c) continue;
      if (seen.emplace(std::min(a, c), std::max(a, c)).second) {
        out.edges.push_back(a);
        out.edges.push_back(c);
      }
    }
  }
  if (out.batches.size() == 1 && out.batches[0].surface < 0) out.batches.clear();
  out.texcoords.clear();  // per vertex (an object's points); corner overrides are a mesh's
  if (f.texcoords.size() == f.positions.size())
    for (const glm::dvec3& t : f.texcoords) out.texcoords.emplace_back(t);
  ++out.topology_version;
  ++out.geometry_version;
}

void update_buffer_positions(const FacetSet& f, MeshBuffers& out) {
  compute_positions_normals(f, out);
  ++out.geometry_version;
}

}  // namespace slv::draw
