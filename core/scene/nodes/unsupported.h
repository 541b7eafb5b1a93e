// Statements that are declared and parsed but that no node implements yet (slf/
// schema.cpp marks them `implemented = false`: the cyclide, curves, sweeps, CSG, fog):
// one warning per kind, nothing drawn, and instancing them is not an error.
#pragma once

#include "scene/node.h"

namespace slv::scene {

class UnsupportedNode : public GeometryNode {
 public:
  UnsupportedNode(const slf::Statement& st, Diagnostics& d);

 protected:
  void evaluate_topology(RefreshContext&) override {}
  void publish(bool) override {}
};

}  // namespace slv::scene
