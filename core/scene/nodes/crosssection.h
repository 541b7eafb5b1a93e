// `crosssection id type circle|star|polyline P [radius r] [slices n] [innerradius r]
// [outerradius r] [surface s] endcrosssection` (spec 3.18, docs/nodes-sweep.md): the 2D
// profile a sweep carries along its path. An attribute node, referred to by id (a
// sweep's `crosssection ID ... endcrosssection` block), never drawn or instanced.
//  - circle: `slices` points on a circle of `radius` (defaults 8 and 1);
//  - star: `slices` outer points at `outerradius` (1) alternating with inner ones at
//    `innerradius` (0.5), default 8 spokes;
//  - polyline P (or bsplinecurve P, beziercurve P): the x and y of the curve's samples
//    (z dropped); closed when its last sample repeats its first (a closed curve, or a
//    polyline back to its start), otherwise open (the sweep makes a ribbon).
// Roles: the type and slices are topology, the radii and the profile's positions
// geometry.
#pragma once

#include <string>
#include <vector>

#include "algorithms/sweep/sweep.h"
#include "scene/node.h"

namespace slv::scene {

class CurveNode;

class CrossSectionNode : public Node {
 public:
  enum class Type { Circle, Star, Curve, Unknown };

  CrossSectionNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;

  Type type() const { return type_; }
  const std::string& type_word() const { return type_word_; }
  const std::string& profile_id() const { return profile_id_; }
  std::string surface() const { return fields_.word("surface"); }
  // The profile curve (type polyline/bsplinecurve/beziercurve), which a sweep
  // refreshes before reading section().
  CurveNode* profile_curve() const { return profile_; }
  // The section at the current values (warnings: parameters adjusted, an unusable
  // profile).
  algo::CrossSection section() const;
  // What a sweep of this section depends on, by role.
  uint64_t topology_signature() const;
  uint64_t geometry_signature() const;

 private:
  Type type_ = Type::Circle;
  std::string type_word_ = "circle", profile_id_;
  CurveNode* profile_ = nullptr;
};

}  // namespace slv::scene
