// A list of point ids that a node takes as input (convexhull, terrain, generalface
// contours): resolution with diagnostics, current positions, and the two signatures
// dirty tracking needs (which points; where they are).
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/nodes/point.h"
#include "scene/scene.h"

namespace slv::scene {

struct PointList {
  std::vector<std::string> ids;
  std::vector<const PointNode*> points;  // resolved (unknown ids are skipped)

  void resolve(const Scene& s, const std::string& owner, SourceLoc loc, Diagnostics& d) {
    points.clear();
    for (const std::string& id : ids) {
      const PointNode* p = s.find_point(id);
      if (!p) d.error(loc, owner + ": unknown point '" + id + "'");
      else points.push_back(p);
    }
  }
  std::vector<glm::dvec3> positions() const {
    std::vector<glm::dvec3> out;
    out.reserve(points.size());
    for (const PointNode* p : points) out.push_back(p->position());
    return out;
  }
  uint64_t identity_sig() const {
    uint64_t h = 23;
    for (const PointNode* p : points) h = mix(h, reinterpret_cast<uintptr_t>(p));
    return h;
  }
  uint64_t position_sig() const {
    uint64_t h = 29;
    for (const PointNode* p : points) h = mix(h, p->version());
    return h;
  }
};

}  // namespace slv::scene
