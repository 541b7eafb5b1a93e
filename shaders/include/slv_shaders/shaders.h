// The GLSL sources of shaders/*.glsl, embedded at build time (embed_shaders.cmake).
#pragma once

#include <string_view>
#include <vector>

namespace slv::shaders {

struct EmbeddedShader {
  const char* name;    // file name, e.g. "surface.vert.glsl"
  const char* source;  // the file's text
};

// Null-terminated table written by the generator.
extern const EmbeddedShader kEmbeddedShaders[];

// The source of the shader file `name`, or an empty view if there is none.
std::string_view source(std::string_view name);

// Every embedded file name, in sorted order.
std::vector<std::string_view> names();

}  // namespace slv::shaders
