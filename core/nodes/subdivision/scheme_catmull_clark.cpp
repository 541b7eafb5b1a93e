// Catmull and Clark 1978, in OpenSubdiv's form (Sdc::Scheme<SCHEME_CATMARK>).
// Face point: the centroid. Smooth edge: (a + b + F0 + F1) / 4. Smooth vertex of
// valence n: (n-2)/n v + 1/n^2 sum(e_j) + 1/n^2 sum(F_j). Crease: midpoint and
// 3/4 v + 1/8 (a + b). Face points are expanded into their parents here, so a level's
// rows depend only on the level above (no ordering inside a level, trivially split
// between threads).
#include "nodes/subdivision/primal_scheme.h"

namespace slv::nodes::subdiv {

namespace {

void add_face_point(const Level& p, uint32_t f, double weight, RowWriter& w) {
  const uint32_t b = p.face_begin[f], n = p.face_size(f);
  const double each = weight / n;
  for (uint32_t k = 0; k < n; ++k) w.add(p.face_verts[b + k], each);
}

class CatmullClark final : public PrimalScheme {
 public:
  Split split() const override { return Split::Quad; }
  bool interpolating() const override { return false; }

  void face_point(const Level& p, uint32_t f, RowWriter& w) const override { add_face_point(p, f, 1.0, w); }

  void edge_smooth(const Level& p, uint32_t e, RowWriter& w) const override {
    w.add(p.edge_verts[2 * e], 0.25);
    w.add(p.edge_verts[2 * e + 1], 0.25);
    add_face_point(p, p.edge_faces[2 * e], 0.25, w);
    add_face_point(p, p.edge_faces[2 * e + 1], 0.25, w);
  }
  void edge_crease(const Level& p, uint32_t e, RowWriter& w) const override { crease_midpoint(p, e, w); }

  void vertex_smooth(const Level& p, uint32_t v, RowWriter& w) const override {
    const uint32_t n = p.valence(v);
    const double inv2 = 1.0 / (double(n) * n);
    w.add(v, double(n - 2) / n);
    for (uint32_t k = p.vedge_begin[v]; k < p.vedge_begin[v + 1]; ++k) w.add(p.other_vertex(p.vedges[k], v), inv2);
    for (uint32_t k = p.vface_begin[v]; k < p.vface_begin[v + 1]; ++k) add_face_point(p, p.vfaces[k], inv2, w);
  }
  void vertex_crease(const Level& p, uint32_t v, uint32_t e0, uint32_t e1, RowWriter& w) const override {
    crease_vertex_cubic(p, v, e0, e1, w);
  }
};

}  // namespace

std::unique_ptr<PrimalScheme> make_catmull_clark() { return std::make_unique<CatmullClark>(); }

}  // namespace slv::nodes::subdiv
