#include "render/gl_program.h"

#include "slv_shaders/shaders.h"

namespace slv::render {
namespace {

bool compile(GLenum type, const std::vector<std::string_view>& files, GLuint* out,
             std::string* error) {
  std::string src = "#version 330 core\n";
  for (std::string_view f : files) {
    std::string_view s = shaders::source(f);
    if (s.empty()) {
      if (error) *error = "missing embedded shader " + std::string(f);
      return false;
    }
    src += "#line 1\n";
    src.append(s);
    src += '\n';
  }
  GLuint sh = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetShaderInfoLog(sh, sizeof log - 1, nullptr, log);
    if (error) *error = "compiling " + std::string(files.back()) + ": " + log;
    glDeleteShader(sh);
    return false;
  }
  *out = sh;
  return true;
}

}  // namespace

GlProgram::~GlProgram() {
  // Only delete with a loaded GL (a program never built has id 0).
  if (id_ && glDeleteProgram) glDeleteProgram(id_);
}

bool GlProgram::build(const std::vector<std::string_view>& vert,
                      const std::vector<std::string_view>& geom,
                      const std::vector<std::string_view>& frag, std::string* error) {
  GLuint vs = 0, gs = 0, fs = 0;
  if (!compile(GL_VERTEX_SHADER, vert, &vs, error)) return false;
  if (!geom.empty() && !compile(GL_GEOMETRY_SHADER, geom, &gs, error)) {
    glDeleteShader(vs);
    return false;
  }
  if (!compile(GL_FRAGMENT_SHADER, frag, &fs, error)) {
    glDeleteShader(vs);
    if (gs) glDeleteShader(gs);
    return false;
  }
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  if (gs) glAttachShader(prog, gs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  glDeleteShader(vs);
  if (gs) glDeleteShader(gs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetProgramInfoLog(prog, sizeof log - 1, nullptr, log);
    if (error) *error = "linking " + std::string(frag.back()) + ": " + log;
    glDeleteProgram(prog);
    return false;
  }
  if (id_) glDeleteProgram(id_);
  id_ = prog;
  locs_.clear();
  return true;
}

GLint GlProgram::loc(const char* name) {
  auto it = locs_.find(name);
  if (it != locs_.end()) return it->second;
  GLint l = glGetUniformLocation(id_, name);
  locs_.emplace(name, l);
  return l;
}

}  // namespace slv::render
