// Loop 1987, in OpenSubdiv's form (Sdc::Scheme<SCHEME_LOOP>). Smooth edge:
// 3/8 (a + b) + 1/8 (c + d), c and d opposite the edge. Smooth vertex of valence n:
// (1 - n beta) v + beta sum(e_j) with Loop's own beta = (5/8 - (3/8 + cos(2 pi/n)/4)^2)/n
// (not Warren's 3/(8n)). Crease: midpoint and 3/4 v + 1/8 (a + b).
#include <cmath>
#include <numbers>

#include "nodes/subdivision/primal_scheme.h"

namespace slv::nodes::subdiv {

namespace {

class Loop final : public PrimalScheme {
 public:
  Split split() const override { return Split::Triangle; }
  bool interpolating() const override { return false; }

  void edge_smooth(const Level& p, uint32_t e, RowWriter& w) const override {
    w.push(p.edge_verts[2 * e], 0.375);  // four distinct vertices: no search
    w.push(p.edge_verts[2 * e + 1], 0.375);
    for (int s = 0; s < 2; ++s) {
      const uint32_t f = p.edge_faces[2 * e + s];
      const uint32_t c = p.corner_of_edge(f, e), b = p.face_begin[f];
      w.push(p.face_verts[b + (c - b + 2) % 3], 0.125);  // the corner opposite e
    }
  }
  void edge_crease(const Level& p, uint32_t e, RowWriter& w) const override { crease_midpoint(p, e, w); }

  void vertex_smooth(const Level& p, uint32_t v, RowWriter& w) const override {
    const uint32_t n = p.valence(v);
    double beta;
    if (n == 6) {
      beta = 1.0 / 16.0;
    } else {
      const double t = 0.375 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
      beta = (0.625 - t * t) / n;
    }
    w.push(v, 1.0 - n * beta);  // distinct neighbours: no search
    for (uint32_t k = p.vedge_begin[v]; k < p.vedge_begin[v + 1]; ++k) w.push(p.other_vertex(p.vedges[k], v), beta);
  }
  void vertex_crease(const Level& p, uint32_t v, uint32_t e0, uint32_t e1, RowWriter& w) const override {
    crease_vertex_cubic(p, v, e0, e1, w);
  }
};

}  // namespace

std::unique_ptr<PrimalScheme> make_loop() { return std::make_unique<Loop>(); }

}  // namespace slv::nodes::subdiv
