#include "scene/nodes/surface.h"

#include "scene/texture_images.h"

namespace slv::scene {

SurfaceNode::SurfaceNode(const slf::Statement& st, Diagnostics& d) : Node(NodeKind::Surface, st, d) {
  const std::string file = bitmap();
  if (file.empty()) return;
  const slf::Field* f = st.field("bitmap");
  const SourceLoc at = f ? f->loc : st.loc;
  std::span<const Slot> args = fields_.slots("bitmap");
  // The mode: SLF_TEXMAP when not written (a SLIDE file always writes it).
  const double mode = args.size() > 1 ? args[1].number : 1.0;
  if (mode == 2.0) {
    texture_mode_ = TextureMode::Environment;
  } else {
    texture_mode_ = TextureMode::Map;
    if (mode != 1.0)
      d.warning(at, "surface " + id() + ": bitmap mode " + (args[1].text.empty() ? std::to_string(mode) : args[1].text) +
                        " is not SLF_TEXMAP (1) or SLF_ENVMAP (2); using SLF_TEXMAP");
  }
  const SourceFiles* files = d.files();
  const std::string from = files && at.file >= 0 && at.file < files->count() ? files->path(at.file) : "";
  const std::string path = resolve_beside(file, from);
  std::string why;
  texture_ = texture_image(path, &why);
  if (!texture_) {
    d.warning(at, "surface " + id() + ": bitmap \"" + file + "\": " + why + "; the surface is drawn in its colour");
    texture_mode_ = TextureMode::None;
  }
}

Material SurfaceNode::material() const {
  std::span<const Slot> color = fields_.slots("color"), refl = fields_.slots("reflectivity");
  Material m;
  m.color = glm::vec3(color[0].number, color[1].number, color[2].number);
  m.ka = static_cast<float>(refl[0].number);
  m.kd = static_cast<float>(refl[1].number);
  m.ks = static_cast<float>(refl[2].number);
  m.exponent = static_cast<float>(fields_.scalar("exponent").number);
  m.metallic = static_cast<float>(fields_.scalar("metallic").number);
  m.texture = texture_;
  m.texture_mode = texture_mode_;
  return m;
}

}  // namespace slv::scene
