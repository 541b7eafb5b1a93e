#include "algorithms/container/dual.h"

#include "quadedge/mesh_access.h"
#include "quadedge/traverse.h"

namespace slv::algo {

using qe::Index;
using qe::kNone;
using qe::QEdge;

namespace {

bool has_surfaces(const qe::Mesh& m) {
  for (int32_t s : m.face_surface)
    if (s != -1) return true;
  return false;
}

// The surface of the lowest-numbered facet around v (dual.h), -1 if none.
int32_t vertex_surface(const qe::Mesh& m, Index v) {
  Index lowest = kNone;
  for (QEdge e : qe::onext_orbit(m, m.vertex_edge(v))) {
    const Index f = m.left(e);
    if (f != kNone && !m.is_hole(f) && (lowest == kNone || f < lowest)) lowest = f;
  }
  return lowest == kNone || lowest >= m.face_surface.size() ? -1 : m.face_surface[lowest];
}

}  // namespace

glm::dvec3 face_centroid(const qe::Mesh& m, Index f) {
  glm::dvec3 c(0.0);
  size_t n = 0;
  for (QEdge e : qe::lnext_orbit(m, m.face_edge(f))) {
    c += m.position[m.org(e)];
    ++n;
  }
  return n ? c / double(n) : c;
}

qe::PolygonSoup dual_soup(const qe::Mesh& in) {
  qe::PolygonSoup s;
  s.positions.resize(in.face_count());
  for (Index f = 0; f < in.face_count(); ++f)
    if (!in.is_hole(f)) s.positions[f] = face_centroid(in, f);
  s.facet_start.push_back(0);
  std::vector<uint32_t> ring;
  const bool surfaces = has_surfaces(in);
  for (Index v = 0; v < in.vertex_count(); ++v) {
    if (in.vertex_edge(v) == kNone) continue;
    ring.clear();
    bool closed = true;
    // Left(e) is the face between e and Onext(e): the faces come counterclockwise.
    for (QEdge e : qe::onext_orbit(in, in.vertex_edge(v))) {
      const Index f = in.left(e);
      if (f == kNone || in.is_hole(f)) { closed = false; break; }
      ring.push_back(f);
    }
    if (closed && ring.size() >= 3) {
      s.add_facet(ring.data(), ring.size());
      if (surfaces) s.facet_surface.push_back(vertex_surface(in, v));
    }
  }
  return s;
}

void dual_mesh(const qe::Mesh& in_raw, qe::Mesh& out) {
  bool closed = true;
  for (Index f = 0; f < in_raw.face_count(); ++f)
    if (in_raw.is_hole(f) && in_raw.face_edge(f) != kNone) closed = false;
  if (!closed) {
    qe::build_mesh(dual_soup(in_raw), out);
    return;
  }
  // Dense edge records make the renaming a plain index map.
  qe::Mesh compacted;
  const qe::Mesh* inp = &in_raw;
  if (in_raw.edge_capacity() != in_raw.edge_count()) {
    compacted = in_raw;
    compacted.compact_edges();
    inp = &compacted;
  }
  const qe::Mesh& in = *inp;
  const size_t ne = in.edge_count();
  out.clear();
  for (Index f = 0; f < in.face_count(); ++f) out.add_vertex(face_centroid(in, f));
  qe::MeshAccess::allocate_edges(out, ne);
  auto& onext = qe::MeshAccess::onext(out);
  auto& org = qe::MeshAccess::org(out);
  // Dual quarter-edge x stands for primal Rot(x); Onext carries over under the same map.
  const auto to_in = [](QEdge x) { return qe::rot(x); };
  const auto to_out = [](QEdge q) { return qe::invrot(q); };
  for (QEdge x = 0; x < 4 * ne; ++x) {
    onext[x] = to_out(in.onext(to_in(x)));
    org[x] = in.org(to_in(x));
  }
  out.edge_sharpness.assign(in.edge_sharpness.begin(), in.edge_sharpness.begin() + ne);
  auto& vedge = qe::MeshAccess::vertex_edge(out);
  for (Index f = 0; f < in.face_count(); ++f)
    vedge[f] = in.face_edge(f) == kNone ? kNone : to_out(qe::invrot(in.face_edge(f)));
  const bool surfaces = has_surfaces(in);
  for (Index v = 0; v < in.vertex_count(); ++v) {
    const bool used = in.vertex_edge(v) != kNone;
    const Index f = out.add_face(!used);  // an isolated primal vertex: an empty hole record
    qe::MeshAccess::face_edge(out)[f] = used ? to_out(qe::rot(in.vertex_edge(v))) : kNone;
    if (used && surfaces) out.face_surface[f] = vertex_surface(in, v);
  }
}

}  // namespace slv::algo
