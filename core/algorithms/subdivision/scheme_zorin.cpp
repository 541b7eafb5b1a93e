// ZORIN: the modified butterfly of Zorin, Schroeder and Sweldens (SIGGRAPH 1996),
// interpolating and C1 at extraordinary vertices.
//  - both ends regular (interior, valence 6): the 10-point stencil
//    1/2 - w (a, b), 1/8 + 2w (c, d), -1/16 - w (4 wings), w (2 far tips), w = kTenPointW;
//  - one end extraordinary (interior, valence K != 6): that end gets 3/4 and its ring
//    e_0..e_{K-1} (e_0 the other end) gets s_j = (1/4 + cos(2 pi j/K) + 1/2 cos(4 pi j/K))/K
//    for K >= 5, (5/12, -1/12, -1/12) for K = 3 and (3/8, 0, -1/8, 0) for K = 4;
//  - both ends extraordinary: the mean of the two one-sided stencils;
//  - an end on a boundary or crease: the 8-point butterfly (with reflected wings) unless
//    the other end is extraordinary, whose one-sided stencil is then used.
// Sharp and boundary edges use the 4-point curve rule.
#include <cmath>
#include <numbers>

#include "algorithms/subdivision/primal_scheme.h"
#include "algorithms/subdivision/triangle_neighbourhood.h"

namespace slv::algo::subdiv {

// Small tension of the ten-point stencil: w = 0 is the 8-point butterfly with tension
// 1/16, w = -1/16 the 4-point curve rule along the edge.
inline constexpr double kTenPointW = -1.0 / 64.0;

namespace {

// Zorin's weights for the ring of an extraordinary vertex of valence K.
double zorin_weight(uint32_t K, uint32_t j) {
  if (K == 3) return j == 0 ? 5.0 / 12.0 : -1.0 / 12.0;
  if (K == 4) return j == 0 ? 3.0 / 8.0 : j == 2 ? -1.0 / 8.0 : 0.0;
  const double t = 2.0 * std::numbers::pi * j / K;
  return (0.25 + std::cos(t) + 0.5 * std::cos(2.0 * t)) / K;
}

class Zorin final : public PrimalScheme {
 public:
  Split split() const override { return Split::Triangle; }
  bool interpolating() const override { return true; }

  void edge_smooth(const Level& p, uint32_t e, RowWriter& w) const override {
    const uint32_t a = p.edge_verts[2 * e], b = p.edge_verts[2 * e + 1];
    const bool ca = ordered_ring(p, a, b, ring_a_) && smooth_vertex(p, a);
    const bool cb = ordered_ring(p, b, a, ring_b_) && smooth_vertex(p, b);
    const bool xa = ca && ring_a_.size() != 6, xb = cb && ring_b_.size() != 6;
    if (ca && cb && !xa && !xb) {
      const double tw = kTenPointW;
      w.add(a, 0.5 - tw);
      w.add(b, 0.5 - tw);
      for (int s = 0; s < 2; ++s) {
        const uint32_t f = p.edge_faces[2 * e + s];
        w.add(opposite_vertex(p, f, e), 0.125 + 2.0 * tw);
        const uint32_t fb = p.face_begin[f];
        for (uint32_t c = fb; c < fb + 3; ++c)
          if (p.face_edges[c] != e) add_wing(p, f, p.face_edges[c], -1.0 / 16.0 - tw, w);
      }
      w.add(ring_a_[3], tw);  // the far tips, straight across a and b
      w.add(ring_b_[3], tw);
    } else if (xa && xb) {
      one_sided(a, ring_a_, 0.5, w);
      one_sided(b, ring_b_, 0.5, w);
    } else if (xa) {
      one_sided(a, ring_a_, 1.0, w);
    } else if (xb) {
      one_sided(b, ring_b_, 1.0, w);
    } else {
      butterfly_eight_point(p, e, 1.0 / 16.0, w);
    }
  }
  void edge_crease(const Level& p, uint32_t e, RowWriter& w) const override { crease_four_point(p, e, w); }

 private:
  // Interior and without sharp edges or sharpness: Zorin's interior rules apply.
  static bool smooth_vertex(const Level& p, uint32_t v) {
    if (p.vertex_sharpness[v] > 0.0f) return false;
    for (uint32_t k = p.vedge_begin[v]; k < p.vedge_begin[v + 1]; ++k)
      if (p.edge_sharpness[p.vedges[k]] > 0.0f) return false;
    return true;
  }
  static void one_sided(uint32_t v, const std::vector<uint32_t>& ring, double scale, RowWriter& w) {
    const uint32_t K = static_cast<uint32_t>(ring.size());
    w.add(v, 0.75 * scale);
    for (uint32_t j = 0; j < K; ++j) w.add(ring[j], zorin_weight(K, j) * scale);
  }
  mutable std::vector<uint32_t> ring_a_, ring_b_;
};

}  // namespace

std::unique_ptr<PrimalScheme> make_zorin() { return std::make_unique<Zorin>(); }

}  // namespace slv::algo::subdiv
