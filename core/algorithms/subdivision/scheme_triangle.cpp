// TRIANGLE: the 1-to-4 split with new vertices at the edge midpoints (C0,
// interpolating; OpenSubdiv's Bilinear on triangles). Sharpness changes nothing: every
// rule is already linear.
#include "algorithms/subdivision/primal_scheme.h"

namespace slv::algo::subdiv {

namespace {

// The 1-to-4 split with new vertices at edge midpoints (C0, interpolating). Sharpness
// changes nothing: every rule is already linear.
class LinearTriangle final : public PrimalScheme {
 public:
  Split split() const override { return Split::Triangle; }
  bool interpolating() const override { return true; }
  void edge_smooth(const Level& p, uint32_t e, RowWriter& w) const override { crease_midpoint(p, e, w); }
  void edge_crease(const Level& p, uint32_t e, RowWriter& w) const override { crease_midpoint(p, e, w); }
};

}  // namespace

std::unique_ptr<PrimalScheme> make_linear_triangle() { return std::make_unique<LinearTriangle>(); }

}  // namespace slv::algo::subdiv
