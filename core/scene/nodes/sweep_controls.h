// What the controlpoints of a sweep's path do to its cross-section, per path sample
// (docs/nodes-sweep.md, "Controlpoints"): scale (sx, sy), rotation about the path (rz),
// tilt (rx, ry) and the key section each ring carries. Control k sits at the fraction
// k / (K - 1) of the curve's parameter range (k / K on a closed curve, whose last control
// blends back into its first); between two controls every value is interpolated
// linearly, angles component by component (so rz = 720 is two turns, not none).
//
// Key sections: a controlpoint's own crosssection, else the sweep's (plain points and
// controlpoints without one). A key is used only when it has the sweep's section's
// point count and closedness (blending pairs points by index); otherwise the sweep's
// section stands in at that control and a warning says why.
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "algorithms/sweep/sweep.h"

namespace slv::scene {

class ControlPointNode;

struct SweepControls {
  // One per sample, or empty when no entry of the path's list is a controlpoint.
  std::vector<glm::dvec2> scale, tilt;
  std::vector<double> rotation;
  // Key sections back to back and, per sample, u in [0, K] (algo::SweepInput); both
  // empty when no controlpoint names a crosssection.
  std::vector<glm::dvec2> keys;
  std::vector<double> section_at;
  std::vector<std::string> warnings;
};

// `controls`: the path's list (nullptr for plain points); `params`: the curve parameter
// of each sample (empty: by sample index); [t0, t1] the curve's parameter range;
// `wrap`: a closed curve. `shape` maps a section point (x, y, 0, 1) as the sweep's
// crosssection transform does; `base` is the sweep's section after it.
SweepControls sweep_controls(const std::vector<const ControlPointNode*>& controls, size_t samples,
                             const std::vector<double>& params, double t0, double t1, bool wrap,
                             const algo::CrossSection& base, const glm::dmat4& shape);

}  // namespace slv::scene
