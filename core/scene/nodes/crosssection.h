// `crosssection id type circle|star|polyline P [radius r] [slices n] [innerradius r]
// [outerradius r] [surface s] endcrosssection` (spec 3.18, docs/nodes-sweep.md): the 2D
// profile a sweep carries along its path. An attribute node, referred to by id (a
// sweep's `crosssection ID ... endcrosssection` block), never drawn or instanced.
//  - circle: `slices` points on a circle of `radius` (defaults 8 and 1);
//  - star: `slices` outer points at `outerradius` (1) alternating with inner ones at
//    `innerradius` (0.5), default 8 spokes;
//  - polyline P: the x and y of P's points (z dropped); closed when its last point
//    repeats its first, otherwise open (the sweep makes a ribbon).
// Roles: the type and slices are topology, the radii and the profile's positions
// geometry.
#pragma once

#include <string>
#include <vector>

#include "algorithms/sweep/sweep.h"
#include "scene/node.h"
#include "scene/point_list.h"

namespace slv::scene {

// The point ids of a `polyline` statement's pointlist (the polyline node is not
// implemented yet: its statement is read through the scene). False when `id` names
// no polyline.
bool polyline_point_ids(const Scene& s, const std::string& id, std::vector<std::string>* ids);

class CrossSectionNode : public Node {
 public:
  enum class Type { Circle, Star, Polyline, Unknown };

  CrossSectionNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;

  Type type() const { return type_; }
  const std::string& type_word() const { return type_word_; }
  const std::string& profile_id() const { return profile_id_; }
  std::string surface() const { return fields_.word("surface"); }
  // The section at the current values (warnings: parameters adjusted, an unusable
  // profile).
  algo::CrossSection section() const;
  // What a sweep of this section depends on, by role.
  uint64_t topology_signature() const;
  uint64_t geometry_signature() const;

 private:
  Type type_ = Type::Circle;
  std::string type_word_ = "circle", profile_id_;
  PointList profile_;
  bool profile_found_ = false;
};

}  // namespace slv::scene
