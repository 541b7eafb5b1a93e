#include "algorithms/subdivision/level.h"

#include <algorithm>

namespace slv::algo::subdiv {

uint32_t Level::find_edge(uint32_t u, uint32_t w) const {
  for (uint32_t k = vedge_begin[u]; k < vedge_begin[u + 1]; ++k)
    if (other_vertex(vedges[k], u) == w) return vedges[k];
  return kNoIndex;
}

size_t Level::memory_bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return b(face_begin) + b(face_verts) + b(face_edges) + b(edge_verts) + b(edge_faces) +
         b(edge_sharpness) + b(vertex_sharpness) + b(face_hole) + b(vertex_corner) + b(face_origin) +
         b(vedge_begin) + b(vedges) + b(vface_begin) + b(vfaces);
}

void build_incidence(Level& L) {
  const uint32_t nv = L.vertex_count, ne = L.edge_count(), nf = L.face_count();
  L.partial_incidence = false;
  big_assign(L.vedge_begin, nv + 1, 0u);
  for (uint32_t k = 0; k < 2 * ne; ++k) ++L.vedge_begin[L.edge_verts[k] + 1];
  for (uint32_t v = 0; v < nv; ++v) L.vedge_begin[v + 1] += L.vedge_begin[v];
  big_resize(L.vedges, 2 * size_t(ne));
  {
    std::vector<uint32_t> fill(L.vedge_begin.begin(), L.vedge_begin.end() - 1);
    for (uint32_t e = 0; e < ne; ++e) {
      L.vedges[fill[L.edge_verts[2 * e]]++] = e;
      L.vedges[fill[L.edge_verts[2 * e + 1]]++] = e;
    }
  }
  big_assign(L.vface_begin, nv + 1, 0u);
  for (uint32_t v : L.face_verts) ++L.vface_begin[v + 1];
  for (uint32_t v = 0; v < nv; ++v) L.vface_begin[v + 1] += L.vface_begin[v];
  big_resize(L.vfaces, L.face_verts.size());
  std::vector<uint32_t> fill(L.vface_begin.begin(), L.vface_begin.end() - 1);
  for (uint32_t f = 0; f < nf; ++f)
    for (uint32_t c = L.face_begin[f]; c < L.face_begin[f + 1]; ++c) L.vfaces[fill[L.face_verts[c]]++] = f;
}

size_t build_edges(Level& L) {
  const uint32_t nf = L.face_count();
  const size_t nc = L.face_verts.size();
  struct Half {
    uint64_t key;  // (min vertex, max vertex)
    uint32_t corner;
  };
  std::vector<Half> halves(nc);
  std::vector<uint32_t> corner_face(nc);
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t b = L.face_begin[f], n = L.face_size(f);
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t u = L.face_verts[b + i], w = L.face_verts[b + (i + 1) % n];
      const uint64_t lo = std::min(u, w), hi = std::max(u, w);
      halves[b + i] = {lo << 32 | hi, b + i};
      corner_face[b + i] = f;
    }
  }
  // Sorted by (key, corner): bucket by the smaller vertex (a stable counting sort,
  // halves arrive in corner order), then order each bucket, usually a vertex's few
  // half-edges, by the larger one: a stable insertion sort, or a comparison sort for a
  // big bucket (a hub vertex of a fan: insertion sort is quadratic there), as the
  // quad-edge builder does.
  {
    const uint32_t nv = L.vertex_count;
    std::vector<uint32_t> start(size_t(nv) + 1, 0);
    for (const Half& h : halves) ++start[(h.key >> 32) + 1];
    for (uint32_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<Half> sorted(nc);
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (const Half& h : halves) sorted[fill[h.key >> 32]++] = h;
    constexpr uint32_t kInsertionSortMax = 16;
    for (uint32_t v = 0; v < nv; ++v) {
      if (start[v + 1] - start[v] > kInsertionSortMax) {
        std::sort(sorted.begin() + start[v], sorted.begin() + start[v + 1],
                  [](const Half& a, const Half& b) { return a.key != b.key ? a.key < b.key : a.corner < b.corner; });
        continue;
      }
      for (uint32_t i = start[v] + 1; i < start[v + 1]; ++i) {
        const Half h = sorted[i];
        uint32_t j = i;
        for (; j > start[v] && sorted[j - 1].key > h.key; --j) sorted[j] = sorted[j - 1];
        sorted[j] = h;
      }
    }
    halves.swap(sorted);
  }
  L.face_edges.assign(nc, kNoIndex);
  L.edge_verts.clear();
  L.edge_faces.clear();
  L.edge_verts.reserve(nc);
  L.edge_faces.reserve(nc);
  size_t unpaired = 0;
  auto corner_from = [&](uint32_t c) { return L.face_verts[c]; };
  for (size_t i = 0; i < nc;) {
    size_t j = i;
    while (j < nc && halves[j].key == halves[i].key) ++j;
    // First half-edge starts the edge; the next one in the opposite direction pairs.
    const uint32_t c0 = halves[i].corner;
    const uint32_t e = L.edge_count();
    const uint32_t f0 = corner_face[c0];
    const uint32_t u0 = corner_from(c0);
    const uint32_t n0 = L.face_size(f0), b0 = L.face_begin[f0];
    const uint32_t w0 = L.face_verts[b0 + (c0 - b0 + 1) % n0];
    L.edge_verts.insert(L.edge_verts.end(), {u0, w0});
    L.edge_faces.insert(L.edge_faces.end(), {f0, kNoIndex});
    L.face_edges[c0] = e;
    for (size_t k = i + 1; k < j; ++k) {
      const uint32_t c = halves[k].corner;
      const bool opposite = corner_from(c) == w0;
      if (opposite && L.edge_faces[2 * e + 1] == kNoIndex && k == i + 1) {
        L.edge_faces[2 * e + 1] = corner_face[c];
        L.face_edges[c] = e;
      } else {  // non-manifold or misoriented: an edge of its own
        ++unpaired;
        const uint32_t f = corner_face[c], n = L.face_size(f), b = L.face_begin[f];
        const uint32_t e2 = L.edge_count();
        L.edge_verts.insert(L.edge_verts.end(), {corner_from(c), L.face_verts[b + (c - b + 1) % n]});
        L.edge_faces.insert(L.edge_faces.end(), {f, kNoIndex});
        L.face_edges[c] = e2;
      }
    }
    i = j;
  }
  L.edge_sharpness.assign(L.edge_count(), 0.0f);
  return unpaired;
}

bool boundary_corners(const Level& L, std::vector<uint32_t>& bout, std::vector<uint32_t>& bin) {
  bout.clear();
  bin.clear();
  for (uint32_t e = 0; e < L.edge_count(); ++e) {
    if (!L.is_boundary_edge(e)) continue;
    if (bout.empty()) {
      bout.assign(L.vertex_count, kNoIndex);
      bin.assign(L.vertex_count, kNoIndex);
    }
    const uint32_t f = L.edge_faces[2 * e], c = L.corner_of_edge(f, e);
    const uint32_t u = L.face_verts[c], w = L.other_vertex(e, u);
    if (bout[u] != kNoIndex || bin[w] != kNoIndex) return false;
    bout[u] = c;
    bin[w] = c;
  }
  return true;
}

}  // namespace slv::algo::subdiv
