// Builds a Scene from .slf text for tests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/nodes/point.h"
#include "scene/scene.h"
#include "slf/parser.h"

namespace slv::test {

struct SceneFixture {
  SourceFiles files;
  Diagnostics diags{&files};
  std::unique_ptr<scene::Scene> scene = std::make_unique<scene::Scene>(diags);
  slf::SceneFile file;

  void load(const std::string& text) {
    file = slf::parse_string(text, "test.slf", files, diags);
    scene->add_file(file);
  }
  // One frame with the given engine (literal-only scenes can pass nullptr).
  scene::Frame frame(scene::ScriptEngine* engine = nullptr) {
    if (engine) scene->evaluate(*engine);
    scene->refresh();
    scene::Frame f;
    scene->build_frame(f);
    return f;
  }
  // "line:col message" of every diagnostic of this severity whose message contains
  // `part`, in the order given (what the tests of located messages compare).
  std::vector<std::string> located(Severity sev, const std::string& part) const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.all())
      if (d.severity == sev && d.message.find(part) != std::string::npos)
        out.push_back(std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + " " + d.message);
    return out;
  }
  bool has_error_containing(const std::string& s) const {
    for (const Diagnostic& d : diags.all())
      if (d.severity == Severity::Error && d.message.find(s) != std::string::npos) return true;
    return false;
  }
};

}  // namespace slv::test
