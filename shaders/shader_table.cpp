#include "slv_shaders/shaders.h"

namespace slv::shaders {

std::string_view source(std::string_view name) {
  for (const EmbeddedShader* s = kEmbeddedShaders; s->name; ++s)
    if (name == s->name) return s->source;
  return {};
}

std::vector<std::string_view> names() {
  std::vector<std::string_view> out;
  for (const EmbeddedShader* s = kEmbeddedShaders; s->name; ++s) out.push_back(s->name);
  return out;
}

}  // namespace slv::shaders
