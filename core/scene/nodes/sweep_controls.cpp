#include "scene/nodes/sweep_controls.h"

#include <algorithm>

#include "scene/nodes/controlpoint.h"
#include "scene/nodes/crosssection.h"

namespace slv::scene {

namespace {

// The key section of one control, or empty (use the sweep's) with a warning.
std::vector<glm::dvec2> key_section(const ControlPointNode& c, const algo::CrossSection& base,
                                    const glm::dmat4& shape, std::vector<std::string>& warnings) {
  const CrossSectionNode* node = c.crosssection();
  if (!node) return {};
  algo::CrossSection cs = node->section();
  for (const std::string& w : cs.warnings) warnings.push_back("crosssection " + node->id() + ": " + w);
  if (cs.points.size() != base.points.size() || cs.closed != base.closed) {
    auto describe = [](const algo::CrossSection& s) {
      return std::to_string(s.points.size()) + " points, " + (s.closed ? "closed" : "open");
    };
    warnings.push_back("controlpoint " + c.id() + ": its crosssection " + node->id() + " (" + describe(cs) +
                       ") cannot blend with the sweep's (" + describe(base) +
                       "; blending pairs the points by index): the sweep's is used there");
    return {};
  }
  for (glm::dvec2& p : cs.points) p = glm::dvec2(shape * glm::dvec4(p, 0.0, 1.0));
  return std::move(cs.points);
}

}  // namespace

SweepControls sweep_controls(const std::vector<const ControlPointNode*>& controls, size_t samples,
                             const std::vector<double>& params, double t0, double t1, bool wrap,
                             const algo::CrossSection& base, const glm::dmat4& shape) {
  SweepControls out;
  const size_t K = controls.size();
  bool any_control = false, any_section = false;
  for (const ControlPointNode* c : controls) {
    any_control |= c != nullptr;
    any_section |= c && c->crosssection();
  }
  if (!any_control || samples == 0) return out;

  std::vector<glm::dvec2> ks(K, glm::dvec2(1.0)), kt(K, glm::dvec2(0.0));
  std::vector<double> kr(K, 0.0);
  for (size_t k = 0; k < K; ++k)
    if (const ControlPointNode* c = controls[k]) {
      ks[k] = glm::dvec2(c->scale());
      kt[k] = glm::dvec2(c->rotate());
      kr[k] = c->rotate().z;
    }
  if (any_section) {
    bool any_key = false;
    for (size_t k = 0; k < K; ++k) {
      std::vector<glm::dvec2> key;
      if (controls[k]) key = key_section(*controls[k], base, shape, out.warnings);
      any_key |= !key.empty();
      if (key.empty()) key = base.points;  // the shaped sweep section
      out.keys.insert(out.keys.end(), key.begin(), key.end());
    }
    if (!any_key) out.keys.clear();  // every one fell back: no morph
  }

  const double spans = wrap ? double(K) : double(std::max<size_t>(K, 1) - 1);
  for (size_t i = 0; i < samples; ++i) {
    const double t = params.empty() ? double(i) : params[i];
    const double f = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
    const double u = f * spans;
    const size_t k = std::min(size_t(u), K - 1);
    const size_t k1 = wrap ? (k + 1) % K : std::min(k + 1, K - 1);
    const double w = std::min(u - double(k), 1.0);
    out.scale.push_back(ks[k] * (1 - w) + ks[k1] * w);
    out.tilt.push_back(kt[k] * (1 - w) + kt[k1] * w);
    out.rotation.push_back(kr[k] * (1 - w) + kr[k1] * w);
    if (!out.keys.empty()) out.section_at.push_back(u);
  }
  // No tilt anywhere: leave it empty, so the sweeper takes its plain path.
  if (std::all_of(kt.begin(), kt.end(), [](const glm::dvec2& v) { return v == glm::dvec2(0.0); })) out.tilt.clear();
  return out;
}

}  // namespace slv::scene
