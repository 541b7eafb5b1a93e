#include "algorithms/offset/input_topology.h"

#include <algorithm>

namespace slv::algo::offset_detail {

namespace {

// The Lnext orbit of face f as origin vertices; false if the orbit is corrupt.
bool face_loop(const qe::Mesh& mesh, qe::Index f, size_t max_len,
               std::vector<qe::QEdge>& edges) {
  edges.clear();
  const qe::QEdge start = mesh.face_edge(f);
  if (start == qe::kNone) return false;
  qe::QEdge e = start;
  do {
    if (edges.size() > max_len) return false;
    edges.push_back(e);
    e = mesh.lnext(e);
  } while (e != start);
  return edges.size() >= 3;
}

}  // namespace

InputTopology extract_topology(const qe::Mesh& mesh) {
  InputTopology t;
  t.vertex_count = mesh.vertex_count();
  t.edge_count = mesh.edge_count();
  t.face_count = mesh.face_count();
  const size_t max_len = 2 * t.edge_count + 1;
  t.facet_start.push_back(0);
  t.loop_start.push_back(0);
  std::vector<qe::QEdge> edges;
  for (qe::Index f = 0; f < mesh.face_count(); ++f) {
    if (!face_loop(mesh, f, max_len, edges)) continue;
    if (!mesh.is_hole(f)) {
      for (qe::QEdge e : edges) t.facet_vertex.push_back(mesh.org(e));
      t.facet_start.push_back(static_cast<uint32_t>(t.facet_vertex.size()));
      t.facet_face.push_back(f);
      continue;
    }
    // A hole's Lnext orbit runs against the facets around it: reverse it. Edge g of
    // the hole is edge sym(g) = dest(g) -> org(g) of the facet right(g).
    const size_t first = t.loop_vertex.size();
    for (auto it = edges.rbegin(); it != edges.rend(); ++it) {
      t.loop_vertex.push_back(mesh.dest(*it));
      t.loop_face.push_back(mesh.right(*it));
    }
    // Drop loops that border no facet at all (an edge with holes on both sides).
    bool ok = true;
    for (size_t i = first; i < t.loop_vertex.size(); ++i)
      if (t.loop_face[i] == qe::kNone || t.loop_face[i] >= mesh.face_count() ||
          mesh.is_hole(t.loop_face[i]))
        ok = false;
    if (!ok) {
      t.loop_vertex.resize(first);
      t.loop_face.resize(first);
      continue;
    }
    t.loop_start.push_back(static_cast<uint32_t>(t.loop_vertex.size()));
  }
  t.vertex_used.assign(t.vertex_count, 0);
  for (qe::Index v : t.facet_vertex) t.vertex_used[v] = 1;
  return t;
}

}  // namespace slv::algo::offset_detail
