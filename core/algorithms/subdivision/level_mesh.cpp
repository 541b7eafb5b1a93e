#include "algorithms/subdivision/level_mesh.h"

#include <algorithm>

#include "quadedge/builder.h"
#include "quadedge/mesh_access.h"

namespace slv::algo::subdiv {

namespace {

using qe::MeshAccess;
using qe::QEdge;

// The fallback: through the kernel's builder (holes dropped, anything repaired).
std::vector<uint32_t> via_builder(const Level& L, qe::Mesh& out, std::string& warning,
                                  const std::vector<int32_t>& face_surface) {
  qe::PolygonSoup soup;
  soup.positions.assign(L.vertex_count, glm::dvec3(0.0));
  soup.facet_start.push_back(0);
  for (uint32_t f = 0; f < L.face_count(); ++f) {
    if (!L.face_hole.empty() && L.face_hole[f]) continue;
    soup.facet_vertices.insert(soup.facet_vertices.end(), L.face_verts.begin() + L.face_begin[f],
                               L.face_verts.begin() + L.face_begin[f + 1]);
    soup.facet_start.push_back(static_cast<uint32_t>(soup.facet_vertices.size()));
    if (!face_surface.empty()) soup.facet_surface.push_back(face_surface[f]);  // (the builder maps them to its facets)
  }
  for (uint32_t e = 0; e < L.edge_count(); ++e)
    if (L.edge_sharpness[e] > 0.0f && !L.is_boundary_edge(e))
      soup.edge_tags.push_back({L.edge_verts[2 * e], L.edge_verts[2 * e + 1], L.edge_sharpness[e]});
  soup.vertex_sharpness = L.vertex_sharpness;
  soup.vertex_corner = L.vertex_corner;
  const qe::BuildReport rep = qe::build_mesh(soup, out);
  // Dropped faces leave isolated vertices: expected for None, not a repair to report.
  if (!rep.ok() && (rep.flipped_facets.size() || rep.nonmanifold_edges.size() || rep.orientation_conflicts.size() ||
                    rep.degenerate_facets.size() || rep.vertex_source.size()))
    warning = rep.summary();
  return rep.vertex_source;
}

}  // namespace

std::vector<uint32_t> level_to_mesh(const Level& L, qe::Mesh& out, std::string& warning,
                                    const std::vector<int32_t>& face_surface) {
  warning.clear();
  const uint32_t nv = L.vertex_count, nf = L.face_count(), ne = L.edge_count();
  bool direct = !L.has_holes();
  // Each boundary vertex must have exactly one boundary fan (no bow-ties).
  std::vector<uint32_t> bout, bin;
  direct = direct && boundary_corners(L, bout, bin);
  if (!direct) return via_builder(L, out, warning, face_surface);

  out.clear();
  qe::reserve_big(MeshAccess::onext(out), 4 * size_t(ne));  // kept by allocate_edges' assign
  qe::reserve_big(MeshAccess::org(out), 4 * size_t(ne));
  qe::reserve_big(out.edge_sharpness, ne);
  MeshAccess::allocate_edges(out, ne);
  auto& onext = MeshAccess::onext(out);
  auto& org = MeshAccess::org(out);
  auto& vedge = MeshAccess::vertex_edge(out);
  big_assign(out.position, nv, glm::dvec3(0.0));
  big_assign(vedge, nv, qe::kNone);
  // The quarter-edge of each corner: edge e in the direction the face walks it.
  auto qc = [&](uint32_t c) {
    const uint32_t e = L.face_edges[c];
    return L.edge_verts[2 * e] == L.face_verts[c] ? qe::primal(e) : qe::sym(qe::primal(e));
  };
  // One pass over the corners: origin, Onext (Lprev(e) = Sym(Onext(e))) and left face.
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t b = L.face_begin[f], n = L.face_size(f);
    QEdge prev = qc(b + n - 1);
    for (uint32_t c = b; c < b + n; ++c) {
      const QEdge q = qc(c);
      org[q] = L.face_verts[c];
      vedge[L.face_verts[c]] = q;
      onext[q] = qe::sym(prev);
      org[qe::invrot(q)] = f;
      prev = q;
    }
  }
  // Boundary: the reverse of the in-edge leaves v with the hole on its left; across
  // the hole, counter-clockwise, comes the out-edge.
  for (uint32_t v = 0; v < bout.size(); ++v) {
    if (bout[v] == kNoIndex) continue;
    const QEdge in_rev = qe::sym(qc(bin[v]));
    org[in_rev] = v;
    onext[in_rev] = qc(bout[v]);
  }
  MeshAccess::derive_dual_onext(out);
  MeshAccess::size_vertices(out);
  out.vertex_corner.assign(L.vertex_corner.begin(), L.vertex_corner.end());
  out.vertex_sharpness.assign(L.vertex_sharpness.begin(), L.vertex_sharpness.end());
  out.vertex_corner.resize(nv, 0);
  out.vertex_sharpness.resize(nv, 0.0f);

  auto& fedge = MeshAccess::face_edge(out);
  big_assign(out.face_hole, nf, uint8_t(0));
  big_assign(out.face_surface, nf, int32_t(-1));
  if (!face_surface.empty()) std::copy(face_surface.begin(), face_surface.begin() + nf, out.face_surface.begin());
  big_assign(fedge, nf, qe::kNone);
  for (uint32_t f = 0; f < nf; ++f) fedge[f] = qc(L.face_begin[f]);
  for (uint32_t v = 0; v < bout.size(); ++v)  // one hole per boundary loop
    if (bout[v] != kNoIndex) close_boundary_loop(out, qe::sym(qc(bout[v])));
  for (uint32_t e = 0; e < ne; ++e)
    if (!L.is_boundary_edge(e)) out.edge_sharpness[e] = L.edge_sharpness[e];
  return {};
}

void close_boundary_loop(qe::Mesh& out, QEdge s) {
  auto& org = MeshAccess::org(out);
  if (org[qe::invrot(s)] != qe::kNone) return;
  const qe::Index hole = out.add_face(true);
  QEdge e = s;
  do {
    org[qe::invrot(e)] = hole;
    e = out.lnext(e);
  } while (e != s);
  MeshAccess::face_edge(out)[hole] = s;
}

}  // namespace slv::algo::subdiv
