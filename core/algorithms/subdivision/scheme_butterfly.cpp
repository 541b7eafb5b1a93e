// BUTTERFLY: Dyn, Levin and Gregory 1990 (ACM TOG 9(2)), interpolating. Old vertices
// stay; a smooth edge gets the 8-point stencil 1/2 (a, b), 2w (c, d), -w (4 wings)
// with w = 1/16. Sharp edges follow the 4-point curve rule along the crease.
#include "algorithms/subdivision/primal_scheme.h"
#include "algorithms/subdivision/triangle_neighbourhood.h"

namespace slv::algo::subdiv {

namespace {

class Butterfly final : public PrimalScheme {
 public:
  Split split() const override { return Split::Triangle; }
  bool interpolating() const override { return true; }
  void edge_smooth(const Level& p, uint32_t e, RowWriter& w) const override {
    butterfly_eight_point(p, e, 1.0 / 16.0, w);
  }
  void edge_crease(const Level& p, uint32_t e, RowWriter& w) const override { crease_four_point(p, e, w); }
};

}  // namespace

std::unique_ptr<PrimalScheme> make_butterfly() { return std::make_unique<Butterfly>(); }

}  // namespace slv::algo::subdiv
