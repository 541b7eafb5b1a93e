// `surface id [color (r g b)] [reflectivity (ka kd ks)] [exponent e] [metallic m]
// [bitmap "file" [SLF_TEXMAP | SLF_ENVMAP]] endsurface` (spec 3.1): plain data that
// faces, instances and geometry nodes refer to by id. The bitmap is read when the
// surface is made (scene/texture_images.h: beside the statement's file, else in the
// scene's folder); a file that cannot be read is one warning and the plain colour.
#pragma once

#include <memory>
#include <string>

#include "scene/draw_list.h"
#include "scene/node.h"

namespace slv::scene {

class SurfaceNode : public Node {
 public:
  SurfaceNode(const slf::Statement& st, Diagnostics& d);
  Material material() const;
  std::string bitmap() const { return fields_.word("bitmap"); }

 private:
  std::shared_ptr<const io::Image> texture_;
  TextureMode texture_mode_ = TextureMode::None;
};

}  // namespace slv::scene
