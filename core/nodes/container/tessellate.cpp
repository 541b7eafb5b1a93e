#include "nodes/container/tessellate.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "quadedge/traverse.h"
#include "util/parallel.h"

namespace slv::nodes {

namespace {
std::atomic<uint64_t> next_buffer_id{1u << 20};  // far from ids other modules may count from 1

// acos on [-1, 1], absolute error < 7e-5 (Abramowitz and Stegun 4.4.45).
inline float fast_acos(float x) {
  const float a = std::fabs(x);
  const float r = std::sqrt(1.0f - a) * (1.5707288f + a * (-0.2121144f + a * (0.0742610f - 0.0187293f * a)));
  return x < 0 ? 3.14159265f - r : r;
}

inline glm::vec3 unit_or_z(const glm::vec3& n) {
  const float len = glm::length(n);
  return len > 0 ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
}
}  // namespace

void Tessellator::build(const qe::Mesh& mesh, scene::MeshBuffers& out) {
  if (out.id == 0) out.id = next_buffer_id++;
  loop_start_.clear();
  loop_vertex_.clear();
  loop_start_.reserve(mesh.face_count() + 1);
  loop_vertex_.reserve(2 * mesh.edge_count());
  std::vector<qe::Index> faces;  // facets in loop order
  faces.reserve(mesh.face_count());
  bool any_surface = false;
  qe::for_each_facet(mesh, [&](qe::Index f) {
    faces.push_back(f);
    any_surface |= f < mesh.face_surface.size() && mesh.face_surface[f] != -1;
  });
  // With surfaces, facets are ordered by surface (stable) so each batch is one range.
  if (any_surface)
    std::stable_sort(faces.begin(), faces.end(),
                     [&](qe::Index a, qe::Index b) { return mesh.face_surface[a] < mesh.face_surface[b]; });
  out.triangles.clear();
  out.batches.clear();
  for (qe::Index f : faces) {
    loop_start_.push_back(uint32_t(loop_vertex_.size()));
    for (qe::QEdge e : qe::lnext_orbit(mesh, mesh.face_edge(f))) loop_vertex_.push_back(mesh.org(e));
    const uint32_t b = loop_start_.back(), n = uint32_t(loop_vertex_.size()) - b;
    if (any_surface && (out.batches.empty() || out.batches.back().surface != mesh.face_surface[f])) {
      const uint32_t first = uint32_t(out.triangles.size() / 3);
      out.batches.push_back({first, 0, mesh.face_surface[f]});
    }
    for (uint32_t i = 1; i + 1 < n; ++i) {
      out.triangles.push_back(loop_vertex_[b]);
      out.triangles.push_back(loop_vertex_[b + i]);
      out.triangles.push_back(loop_vertex_[b + i + 1]);
    }
    if (any_surface) out.batches.back().triangle_count = uint32_t(out.triangles.size() / 3) - out.batches.back().first_triangle;
  }
  loop_start_.push_back(uint32_t(loop_vertex_.size()));
  out.edges.clear();
  out.edges.reserve(2 * mesh.edge_count());
  qe::for_each_live_edge(mesh, [&](qe::Index ed) {
    out.edges.push_back(mesh.org(qe::primal(ed)));
    out.edges.push_back(mesh.dest(qe::primal(ed)));
  });
  vertices_ = mesh.vertex_count();
  out.colors.clear();
  compute_geometry(mesh, out);
  ++out.topology_version;
  ++out.geometry_version;
}

bool Tessellator::update_positions(const qe::Mesh& mesh, scene::MeshBuffers& out) {
  if (mesh.vertex_count() != vertices_ || out.positions.size() != vertices_) return false;
  compute_geometry(mesh, out);
  ++out.geometry_version;
  return true;
}

void Tessellator::compute_geometry(const qe::Mesh& mesh, scene::MeshBuffers& out) {
  const size_t nv = mesh.vertex_count();
  out.positions.resize(nv);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (size_t v = 0; v < nv; ++v) {
    const glm::vec3 p(mesh.position[v]);
    out.positions[v] = p;
    if (mesh.vertex_edge(qe::Index(v)) == qe::kNone) continue;  // unused vertices do not count
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
  out.bbox_min = lo;
  out.bbox_max = hi;

  if (mesh.normal.size() == nv && nv > 0) {
    out.normals.resize(nv);
    for (size_t v = 0; v < nv; ++v) out.normals[v] = glm::vec3(mesh.normal[v]);
    return;
  }
  const size_t nf = loop_start_.empty() ? 0 : loop_start_.size() - 1;
  // Large meshes (a subdivision surface being dragged): the facets are split between
  // two threads, and so is the normalisation.
  util::parallel_sum(nf, kParallelFacets, nv, out.normals, second_sum_,
                     [&](std::vector<glm::vec3>& sum, size_t f0, size_t f1) {
                       accumulate_normals(out.positions, f0, f1, sum);
                     });
  util::parallel_halves(nv, kParallelFacets, [&](size_t v0, size_t v1) {
    for (size_t v = v0; v < v1; ++v) out.normals[v] = unit_or_z(out.normals[v]);
  });
}

// Angle-weighted facet normals of facets [f0, f1), added into sum. The facet normal is
// Newell's (robust for non-planar polygons), taken about the facet's first corner so
// that float precision is relative to the facet's size, not to its distance from the
// origin. Each edge vector is computed once per facet (a corner's angle is between its
// two edges) and the angle comes from a polynomial acos (Abramowitz-Stegun 4.4.45,
// error below 7e-5 rad): weights need no more, and this loop is the per-frame cost of
// a moving mesh. Floats: the inputs are the float positions the renderer draws.
void Tessellator::accumulate_normals(const std::vector<glm::vec3>& pos, size_t f0, size_t f1,
                                     std::vector<glm::vec3>& sum) const {
  constexpr uint32_t kSmall = 16;  // facets up to this size need no heap scratch
  glm::vec3 edge_small[kSmall];
  float len_small[kSmall];
  std::vector<glm::vec3> edge_big;
  std::vector<float> len_big;
  for (size_t f = f0; f < f1; ++f) {
    const uint32_t b = loop_start_[f], n = loop_start_[f + 1] - b;
    const uint32_t* L = loop_vertex_.data() + b;
    glm::vec3* edge = edge_small;
    float* len = len_small;
    if (n > kSmall) {
      edge_big.resize(n);
      len_big.resize(n);
      edge = edge_big.data();
      len = len_big.data();
    }
    const glm::vec3 origin = pos[L[0]];
    glm::vec3 fn(0.0f), prev(0.0f);  // prev: the previous corner relative to origin
    for (uint32_t i = 0; i < n; ++i) {
      const glm::vec3 q = pos[L[i + 1 == n ? 0 : i + 1]] - origin;
      fn += glm::cross(prev, q);
      edge[i] = q - prev;
      len[i] = glm::length(edge[i]);
      prev = q;
    }
    const float flen = glm::length(fn);
    if (!(flen > 0)) continue;
    const glm::vec3 unit = fn / flen;
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t ip = i == 0 ? n - 1 : i - 1;  // edges ip (into the corner) and i (out of it)
      const float l = len[ip] * len[i];
      if (!(l > 0)) continue;
      const float c = std::clamp(-glm::dot(edge[ip], edge[i]) / l, -1.0f, 1.0f);
      sum[L[i]] += fast_acos(c) * unit;
    }
  }
}

void tessellate(const qe::Mesh& mesh, scene::MeshBuffers& out) { Tessellator().build(mesh, out); }

std::vector<glm::vec3> boundary_segments(const qe::Mesh& mesh) {
  std::vector<glm::vec3> pts;
  qe::for_each_live_edge(mesh, [&](qe::Index ed) {
    if (!mesh.is_boundary_edge(ed)) return;
    pts.emplace_back(mesh.position[mesh.org(qe::primal(ed))]);
    pts.emplace_back(mesh.position[mesh.dest(qe::primal(ed))]);
  });
  return pts;
}

std::vector<glm::vec3> edge_segments(const qe::Mesh& mesh) {
  std::vector<glm::vec3> pts;
  pts.reserve(2 * mesh.edge_count());
  qe::for_each_live_edge(mesh, [&](qe::Index ed) {
    pts.emplace_back(mesh.position[mesh.org(qe::primal(ed))]);
    pts.emplace_back(mesh.position[mesh.dest(qe::primal(ed))]);
  });
  return pts;
}

}  // namespace slv::nodes
