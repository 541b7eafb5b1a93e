// `surface id [color (r g b)] [reflectivity (ka kd ks)] [exponent e] [metallic m]
// [bitmap "file" [SLF_TEXMAP]] endsurface` (spec 3.1): plain data that faces,
// instances and geometry nodes refer to by id.
#pragma once

#include <string>

#include "scene/draw_list.h"
#include "scene/node.h"

namespace slv::scene {

class SurfaceNode : public Node {
 public:
  SurfaceNode(const slf::Statement& st, Diagnostics& d);
  Material material() const;
  std::string bitmap() const { return fields_.word("bitmap"); }
};

}  // namespace slv::scene
