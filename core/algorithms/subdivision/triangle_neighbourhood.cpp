#include "algorithms/subdivision/triangle_neighbourhood.h"

namespace slv::algo::subdiv {

uint32_t opposite_vertex(const Level& p, uint32_t f, uint32_t e) {
  const uint32_t b = p.face_begin[f], c = p.corner_of_edge(f, e);
  return p.face_verts[b + (c - b + 2) % 3];
}

void add_wing(const Level& p, uint32_t f, uint32_t side, double weight, RowWriter& out) {
  const uint32_t g = p.edge_faces[2 * side] == f ? p.edge_faces[2 * side + 1] : p.edge_faces[2 * side];
  if (g != kNoIndex) {
    out.add(opposite_vertex(p, g, side), weight);
    return;
  }
  // Reflect the far corner of f through the midpoint of `side`: x + y - o.
  const uint32_t x = p.edge_verts[2 * side], y = p.edge_verts[2 * side + 1];
  out.add(x, weight);
  out.add(y, weight);
  out.add(opposite_vertex(p, f, side), -weight);
}

void butterfly_eight_point(const Level& p, uint32_t e, double w, RowWriter& out) {
  out.add(p.edge_verts[2 * e], 0.5);
  out.add(p.edge_verts[2 * e + 1], 0.5);
  for (int s = 0; s < 2; ++s) {
    const uint32_t f = p.edge_faces[2 * e + s];
    out.add(opposite_vertex(p, f, e), 2.0 * w);
    const uint32_t b = p.face_begin[f];
    for (uint32_t c = b; c < b + 3; ++c)
      if (p.face_edges[c] != e) add_wing(p, f, p.face_edges[c], -w, out);
  }
}

bool ordered_ring(const Level& p, uint32_t v, uint32_t first, std::vector<uint32_t>& ring) {
  ring.clear();
  const uint32_t n = p.valence(v);
  uint32_t e = p.find_edge(v, first);
  if (e == kNoIndex) return false;
  uint32_t w = first, f = p.edge_faces[2 * e];
  ring.push_back(w);
  while (ring.size() < n && f != kNoIndex) {
    const uint32_t x = opposite_vertex(p, f, e);  // the corner of f that is neither v nor w
    e = p.find_edge(v, x);
    ring.push_back(x);
    f = p.edge_faces[2 * e] == f ? p.edge_faces[2 * e + 1] : p.edge_faces[2 * e];
    w = x;
  }
  // Closed: we came back around to the first edge.
  return ring.size() == n && f != kNoIndex && opposite_vertex(p, f, e) == first;
}

}  // namespace slv::algo::subdiv
