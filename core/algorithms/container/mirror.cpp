#include "algorithms/container/mirror.h"

#include "quadedge/mesh_access.h"

namespace slv::algo {

using qe::QEdge;

void mirror_mesh(const qe::Mesh& in, qe::Mesh& out) {
  out = in;
  auto& onext = qe::MeshAccess::onext(out);
  auto& org = qe::MeshAccess::org(out);
  const size_t nq = onext.size();
  for (QEdge q = 0; q < nq; q += 2)
    if (in.edge_alive(qe::edge_of(q))) onext[q] = in.oprev(q);
  qe::MeshAccess::derive_dual_onext(out);
  // Left(e) is Org(InvRot(e)) and Right(e) is Org(Rot(e)): swap the two dual origins.
  for (qe::Index ed = 0; ed < out.edge_capacity(); ++ed)
    if (out.edge_alive(ed)) std::swap(org[4 * ed + 1], org[4 * ed + 3]);
  // A face is now on the left of the reversed edges.
  for (QEdge& e : qe::MeshAccess::face_edge(out))
    if (e != qe::kNone) e = qe::sym(e);
  for (glm::dvec3& n : out.normal) n = -n;
  // A sector that ran counter-clockwise from sharp edge e to the next sharp edge t
  // (qe::Mesh::sector_normal) runs from t to e in the reversed rings, facing the other way.
  for (auto& [e, n] : out.sector_normal) {
    QEdge t = in.onext(e);
    while (t != e && !in.is_crease_edge(qe::edge_of(t))) t = in.onext(t);
    e = t;
    n = -n;
  }
  qe::sort_sector_normals(out.sector_normal);
  // The corner of facet f at vertex v was on the left of e (f lies between e and
  // onext(e)); reversed, f lies on the left of what was onext(e).
  for (auto& c : out.corner_texcoord) c.first = in.onext(c.first);
  qe::sort_corner_texcoords(out.corner_texcoord);
}

}  // namespace slv::algo
