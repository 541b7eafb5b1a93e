// Helpers shared by the slf tests.
#pragma once

#include <string>

#include "slf/parser.h"

namespace slftest {

struct Parsed {
  slv::SourceFiles files;
  slv::Diagnostics diags{&files};
  slv::slf::SceneFile scene;
  std::string all() const { return diags.format_all(); }
};

inline void parse_text(Parsed& p, std::string_view text, const std::string& name = "test.slf") {
  p.scene = slv::slf::parse_string(text, name, p.files, p.diags);
}

inline std::string data(const std::string& rel) { return std::string(SLF_TEST_DATA) + "/" + rel; }

}  // namespace slftest
