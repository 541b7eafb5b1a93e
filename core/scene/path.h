// A path a.b.c in a render statement: a top-level node, then instance ids down the
// hierarchy (Scene::resolve_path follows it).
#pragma once

#include <string>
#include <vector>

#include "util/diagnostics.h"

namespace slv::scene {

struct Path {
  std::vector<std::string> parts;
  std::string text;
  SourceLoc loc;
};
Path parse_path(const std::string& text, SourceLoc loc);

}  // namespace slv::scene
