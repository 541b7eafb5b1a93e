#include "draw/tessellate.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <tuple>

#include <glm/geometric.hpp>

#include "quadedge/traverse.h"
#include "util/parallel.h"

namespace slv::draw {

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

// Finds the vertices to split at sharp edges: for every corner of theirs, named by the
// quarter-edge leaving the vertex with the corner's facet on its left, the output
// vertex of its sector (sorted by quarter-edge, for the loop builder's lookups).
std::vector<std::pair<qe::QEdge, uint32_t>> Tessellator::split_sharp_vertices(const qe::Mesh& mesh,
                                                                               std::vector<uint8_t>& is_split) {
  dup_source_.clear();
  split_outputs_.clear();
  split_starts_.clear();
  std::vector<std::pair<qe::QEdge, uint32_t>> corners;
  // Most meshes have no sharp edge at all: one scan of the array decides (a refined
  // mesh carries its all-zero sharpness too).
  if (std::none_of(mesh.edge_sharpness.begin(), mesh.edge_sharpness.end(), [](float x) { return x > 0.0f; }))
    return corners;
  auto sharp = [&](qe::QEdge e) { return mesh.is_crease_edge(qe::edge_of(e)); };
  const size_t nv = mesh.vertex_count();
  std::vector<uint8_t>& count = is_split;  // sharp edges per vertex (saturating at 2)
  count.clear();
  qe::for_each_live_edge(mesh, [&](qe::Index ed) {
    if (!sharp(qe::primal(ed))) return;
    if (count.empty()) count.assign(nv, 0);
    for (qe::Index v : {mesh.org(qe::primal(ed)), mesh.dest(qe::primal(ed))})
      if (count[v] < 2) ++count[v];
  });
  if (count.empty()) return corners;
  for (qe::Index v = 0; v < nv; ++v) {
    if (count[v] < 2) {
      count[v] = 0;
      continue;
    }
    count[v] = 1;
    // Start the walk at a sharp edge, so that the first sector keeps the vertex itself.
    qe::QEdge start = mesh.vertex_edge(v);
    while (!sharp(start)) start = mesh.onext(start);
    uint32_t output = v;
    split_outputs_.push_back(v);
    split_starts_.push_back(start);
    qe::QEdge e = start;
    do {
      if (!mesh.is_hole(mesh.left(e))) corners.emplace_back(e, output);  // facet between e and onext(e)
      e = mesh.onext(e);
      if (e != start && sharp(e)) {  // a sharp edge begins the next sector
        output = uint32_t(nv + dup_source_.size());
        dup_source_.push_back(v);
        split_outputs_.push_back(output);
        split_starts_.push_back(e);
      }
    } while (e != start);
  }
  std::sort(corners.begin(), corners.end());
  return corners;
}

void Tessellator::build(const qe::Mesh& mesh, MeshBuffers& out) {
  if (out.id == 0) out.id = next_buffer_id++;
  std::vector<uint8_t> is_split;
  const auto split_corners = split_sharp_vertices(mesh, is_split);
  split_facets_.clear();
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
  out.facet_triangles.clear();
  out.facet_triangles.reserve(faces.size());
  seam_source_.clear();
  seam_uv_.clear();
  seam_copies_.clear();
  const bool uv = mesh.texcoord.size() == mesh.vertex_count() && mesh.vertex_count() > 0;
  const bool seams = uv && !mesh.corner_texcoord.empty();
  std::vector<uint32_t> corner_out;  // the current facet's drawn vertices (seams only)
  for (qe::Index f : faces) {
    loop_start_.push_back(uint32_t(loop_vertex_.size()));
    bool touches_split = false;
    for (qe::QEdge e : qe::lnext_orbit(mesh, mesh.face_edge(f))) {
      const qe::Index v = mesh.org(e);
      if (is_split.empty() || !is_split[v]) {
        loop_vertex_.push_back(v);
        continue;
      }
      const auto it = std::lower_bound(split_corners.begin(), split_corners.end(), std::pair{e, uint32_t(0)});
      loop_vertex_.push_back(it != split_corners.end() && it->first == e ? it->second : v);
      touches_split = true;
    }
    if (touches_split) split_facets_.push_back(uint32_t(loop_start_.size() - 1));
    const uint32_t b = loop_start_.back(), n = uint32_t(loop_vertex_.size()) - b;
    const uint32_t* drawn = loop_vertex_.data() + b;
    if (seams) {
      corner_out.clear();
      uint32_t i = 0;
      for (qe::QEdge e : qe::lnext_orbit(mesh, mesh.face_edge(f)))
        corner_out.push_back(seam_vertex(mesh, e, loop_vertex_[b + i++]));
      drawn = corner_out.data();
    }
    if (any_surface && (out.batches.empty() || out.batches.back().surface != mesh.face_surface[f])) {
      const uint32_t first = uint32_t(out.triangles.size() / 3);
      out.batches.push_back({first, 0, mesh.face_surface[f]});
    }
    for (uint32_t i = 1; i + 1 < n; ++i) {
      out.triangles.push_back(drawn[0]);
      out.triangles.push_back(drawn[i]);
      out.triangles.push_back(drawn[i + 1]);
    }
    out.facet_triangles.push_back(n >= 3 ? n - 2 : 0);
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
  out.texcoords.clear();
  if (uv) {
    const size_t nv = vertices_;
    out.texcoords.resize(out.positions.size());
    for (size_t v = 0; v < nv; ++v) out.texcoords[v] = glm::vec2(mesh.texcoord[v]);
    for (size_t k = 0; k < dup_source_.size(); ++k) out.texcoords[nv + k] = out.texcoords[dup_source_[k]];
    const size_t seam0 = nv + dup_source_.size();
    for (size_t k = 0; k < seam_uv_.size(); ++k) out.texcoords[seam0 + k] = seam_uv_[k];
  }
  ++out.topology_version;
  ++out.geometry_version;
}

// Seam corners are rare (a column of a sphere, its poles): a map finds a corner's copy.
uint32_t Tessellator::seam_vertex(const qe::Mesh& mesh, qe::QEdge e, uint32_t output) {
  const auto it = std::lower_bound(mesh.corner_texcoord.begin(), mesh.corner_texcoord.end(),
                                   std::pair{e, glm::dvec3(0.0)},
                                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (it == mesh.corner_texcoord.end() || it->first != e) return output;
  const glm::vec2 uv(it->second);
  const uint32_t copy = uint32_t(mesh.vertex_count() + dup_source_.size() + seam_source_.size());
  const auto [at, fresh] = seam_copies_.try_emplace(std::tuple{output, uv.x, uv.y}, copy);
  if (fresh) {
    seam_source_.push_back(output);
    seam_uv_.push_back(uv);
  }
  return at->second;
}

bool Tessellator::update_positions(const qe::Mesh& mesh, MeshBuffers& out) {
  if (mesh.vertex_count() != vertices_ ||
      out.positions.size() != vertices_ + dup_source_.size() + seam_source_.size())
    return false;
  compute_geometry(mesh, out);
  ++out.geometry_version;
  return true;
}

void Tessellator::compute_geometry(const qe::Mesh& mesh, MeshBuffers& out) {
  compute_vertices(mesh, out);
  if (seam_source_.empty()) return;
  const size_t seam0 = out.positions.size();
  out.positions.resize(seam0 + seam_source_.size());
  out.normals.resize(out.positions.size());
  for (size_t k = 0; k < seam_source_.size(); ++k) {
    out.positions[seam0 + k] = out.positions[seam_source_[k]];
    out.normals[seam0 + k] = out.normals[seam_source_[k]];
  }
}

void Tessellator::compute_vertices(const qe::Mesh& mesh, MeshBuffers& out) {
  const size_t nv = mesh.vertex_count(), nout = nv + dup_source_.size();
  out.positions.resize(nout);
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
  for (size_t k = 0; k < dup_source_.size(); ++k) out.positions[nv + k] = out.positions[dup_source_[k]];

  if (mesh.normal.size() == nv && nv > 0) {
    out.normals.resize(nout);
    for (size_t v = 0; v < nv; ++v) out.normals[v] = glm::vec3(mesh.normal[v]);
    if (split_outputs_.empty()) return;
    // Split vertices: one given normal cannot be both sides of a crease, so each sector
    // takes the mesh's normal for it (sector_normal: a subdivision result's one-sided
    // limit normals), else its own angle-weighted normal from the facets around it.
    split_missing_.clear();  // the outputs whose sector the mesh gives no normal for
    for (size_t k = 0; k < split_outputs_.size(); ++k) {
      if (const glm::dvec3* g = mesh.sector_normal_at(split_starts_[k])) out.normals[split_outputs_[k]] = glm::vec3(*g);
      else split_missing_.push_back(split_outputs_[k]);
    }
    if (split_missing_.empty()) return;
    split_sum_.assign(nout, glm::vec3(0.0f));
    accumulate_facets(out.positions, split_facets_.data(), split_facets_.size(), split_sum_);
    for (uint32_t o : split_missing_) out.normals[o] = unit_or_z(split_sum_[o]);
    return;
  }
  const size_t nf = loop_start_.empty() ? 0 : loop_start_.size() - 1;
  // Large meshes (a subdivision surface being dragged): the facets are split between
  // two threads, and so is the normalisation.
  util::parallel_sum(nf, kParallelFacets, nout, out.normals, second_sum_,
                     [&](std::vector<glm::vec3>& sum, size_t f0, size_t f1) {
                       accumulate_normals(out.positions, f0, f1, sum);
                     });
  util::parallel_halves(nout, kParallelFacets, [&](size_t v0, size_t v1) {
    for (size_t v = v0; v < v1; ++v) out.normals[v] = unit_or_z(out.normals[v]);
  });
}

// accumulate_normals over a list of facets (loop order indices).
void Tessellator::accumulate_facets(const std::vector<glm::vec3>& pos, const uint32_t* facets, size_t n,
                                    std::vector<glm::vec3>& sum) const {
  for (size_t i = 0; i < n; ++i) accumulate_normals(pos, facets[i], facets[i] + 1, sum);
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

void tessellate(const qe::Mesh& mesh, MeshBuffers& out) { Tessellator().build(mesh, out); }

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

}  // namespace slv::draw
