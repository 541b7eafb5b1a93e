#include "scene/path.h"

namespace slv::scene {

Path parse_path(const std::string& text, SourceLoc loc) {
  Path p;
  p.text = text;
  p.loc = loc;
  size_t start = 0;
  while (start <= text.size()) {
    size_t dot = text.find('.', start);
    if (dot == std::string::npos) dot = text.size();
    p.parts.push_back(text.substr(start, dot - start));
    start = dot + 1;
  }
  return p;
}

}  // namespace slv::scene
