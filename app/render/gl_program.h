// Compiling and linking the embedded GLSL programs, with uniform lookup cached.
#pragma once

#include <glad/gl.h>

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace slv::render {

class GlProgram {
 public:
  GlProgram() = default;
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  // Each stage is a list of embedded shader files concatenated after `#version 330
  // core` (e.g. {"lighting.glsl", "surface.vert.glsl"}); an empty geometry list means
  // no geometry stage. false and the compiler's log on failure.
  bool build(const std::vector<std::string_view>& vert, const std::vector<std::string_view>& geom,
             const std::vector<std::string_view>& frag, std::string* error);
  void use() const { glUseProgram(id_); }
  GLint loc(const char* name);  // -1 if the uniform is unused (GL ignores -1)
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
  std::unordered_map<std::string, GLint> locs_;
};

}  // namespace slv::render
