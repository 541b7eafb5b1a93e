#include "algorithms/subdivision/control_level.h"

#include "algorithms/subdivision/face_origin.h"

#include <algorithm>
#include <cmath>

namespace slv::algo::subdiv {

namespace {
float clean_sharpness(float s) { return std::isfinite(s) ? std::clamp(s, 0.0f, kInfiniteSharpness) : (s > 0 ? kInfiniteSharpness : 0.0f); }
}  // namespace

Level control_level(const qe::Mesh& m, BoundaryInterpolation boundary, bool triangulate, ControlLevelReport& rep) {
  Level L;
  control_level(m, boundary, triangulate, rep, L);
  return L;
}

void control_level(const qe::Mesh& m, BoundaryInterpolation boundary, bool triangulate, ControlLevelReport& rep,
                   Level& L) {
  // The face loops are gathered apart first: if they are those L already has (the same
  // control topology rebuilt for another scheme, level count or sharpness), L keeps its
  // pairing and incidence and only the attributes are redone.
  const uint32_t vertex_count = static_cast<uint32_t>(m.vertex_count());
  std::vector<uint32_t> face_begin{0}, face_verts;
  std::vector<uint32_t> corner_rec;  // the mesh edge record of each corner (kNoIndex: a new diagonal)
  std::vector<uint32_t> loop_v, loop_e;
  // Origins are tracked only when a facet has a surface of its own (face_origin.h).
  const bool track = has_face_surfaces(m.face_surface);
  std::vector<uint32_t> face_origin;
  const size_t guard = 2 * m.edge_capacity() + 1;
  for (qe::Index f = 0; f < m.face_count(); ++f) {
    if (m.is_hole(f) || m.face_edge(f) == qe::kNone) continue;
    loop_v.clear();
    loop_e.clear();
    const qe::QEdge e0 = m.face_edge(f);
    qe::QEdge e = e0;
    bool closed = false;
    for (size_t step = 0; step < guard; ++step) {
      loop_v.push_back(m.org(e));
      loop_e.push_back(qe::edge_of(e));
      e = m.lnext(e);
      if (e == e0) { closed = true; break; }
    }
    if (!closed || loop_v.size() < 3) { ++rep.broken_faces; continue; }
    const size_t n = loop_v.size();
    if (triangulate && n > 3) {
      ++rep.triangulated_facets;
      for (size_t i = 1; i + 1 < n; ++i) {  // fan from the first corner
        face_verts.insert(face_verts.end(), {loop_v[0], loop_v[i], loop_v[i + 1]});
        corner_rec.insert(corner_rec.end(), {i == 1 ? loop_e[0] : kNoIndex, loop_e[i], i + 2 == n ? loop_e[n - 1] : kNoIndex});
        face_begin.push_back(static_cast<uint32_t>(face_verts.size()));
        if (track) face_origin.push_back(f);  // every triangle of the fan is facet f's
      }
    } else {
      face_verts.insert(face_verts.end(), loop_v.begin(), loop_v.end());
      corner_rec.insert(corner_rec.end(), loop_e.begin(), loop_e.end());
      face_begin.push_back(static_cast<uint32_t>(face_verts.size()));
      if (track) face_origin.push_back(f);
    }
  }
  // (Equal loops mean equal pairing: a default Level has no faces, and so no edges to
  // pair, exactly like a mesh without faces.)
  rep.topology_reused = L.vertex_count == vertex_count && L.face_begin == face_begin && L.face_verts == face_verts;
  if (rep.topology_reused) {
    std::fill(L.edge_sharpness.begin(), L.edge_sharpness.end(), 0.0f);
  } else {
    const Level fresh;  // every derived array and flag back to its default
    L = fresh;
    L.vertex_count = vertex_count;
    L.face_begin.swap(face_begin);
    L.face_verts.swap(face_verts);
    L.uniform_face_size = L.face_count() ? L.face_size(0) : 0;
    for (uint32_t f = 1; f < L.face_count() && L.uniform_face_size; ++f)
      if (L.face_size(f) != L.uniform_face_size) L.uniform_face_size = 0;
    L.unpaired_edges = build_edges(L);
  }
  rep.unpaired_edges = L.unpaired_edges;
  L.face_origin.swap(face_origin);  // an attribute: redone even when the pairing is kept
  for (size_t c = 0; c < corner_rec.size(); ++c) {
    const uint32_t rec = corner_rec[c];
    if (rec != kNoIndex && rec < m.edge_sharpness.size()) {
      float& s = L.edge_sharpness[L.face_edges[c]];
      s = std::max(s, clean_sharpness(m.edge_sharpness[rec]));
    }
  }
  for (uint32_t e = 0; e < L.edge_count(); ++e)
    if (L.is_boundary_edge(e)) L.edge_sharpness[e] = kInfiniteSharpness;

  L.vertex_sharpness.assign(L.vertex_count, 0.0f);
  L.vertex_corner.assign(L.vertex_count, 0);
  for (uint32_t v = 0; v < L.vertex_count; ++v) {
    if (v < m.vertex_sharpness.size()) L.vertex_sharpness[v] = clean_sharpness(m.vertex_sharpness[v]);
    if (v < m.vertex_corner.size() && m.vertex_corner[v]) {
      L.vertex_corner[v] = 1;
      L.vertex_sharpness[v] = kInfiniteSharpness;
    }
  }
  L.face_hole.assign(L.face_count(), 0);
  if (boundary != BoundaryInterpolation::EdgeOnly) {
    if (!rep.topology_reused || L.vedge_begin.size() != size_t(L.vertex_count) + 1) build_incidence(L);
    std::vector<uint8_t> on_boundary(L.vertex_count, 0);
    for (uint32_t e = 0; e < L.edge_count(); ++e)
      if (L.is_boundary_edge(e)) on_boundary[L.edge_verts[2 * e]] = on_boundary[L.edge_verts[2 * e + 1]] = 1;
    if (boundary == BoundaryInterpolation::EdgeAndCorner) {
      for (uint32_t v = 0; v < L.vertex_count; ++v)
        if (on_boundary[v] && L.vface_count(v) == 1) L.vertex_sharpness[v] = kInfiniteSharpness;
    } else {  // None: OpenSubdiv turns every face touching the boundary into a hole
      for (uint32_t f = 0; f < L.face_count(); ++f)
        for (uint32_t c = L.face_begin[f]; c < L.face_begin[f + 1]; ++c)
          if (on_boundary[L.face_verts[c]]) L.face_hole[f] = 1;
    }
  }
}

}  // namespace slv::algo::subdiv
