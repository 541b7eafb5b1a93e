// `point id ( x y z ) [texture ( u v )] endpoint` (spec 3.2): a position that faces,
// hulls, terrains and generalfaces share by id. Its coordinates are positional
// arguments, so the node makes their slots itself (range-checked, make_coordinate_slots).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "scene/node.h"

namespace slv::scene {

class PointNode : public Node {
 public:
  PointNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  glm::dvec3 position() const { return {xyz_[0].number, xyz_[1].number, xyz_[2].number}; }
  uint64_t version() const { return mix(mix(xyz_[0].version, xyz_[1].version), xyz_[2].version); }
  // `texture (u v [w])`: the coordinate an object gives this point's vertex (spec 3.2).
  bool has_texture() const { return fields_.written("texture"); }
  glm::dvec3 texture() const;
  uint64_t texture_version() const { return fields_.signature(slf::Role::Topology); }

 private:
  std::vector<Slot> xyz_;
};

}  // namespace slv::scene
