// A ScriptEngine for tests without Tcl: a script is a variable name whose value the
// test sets, or "fail" (an error), so dirty tracking and error reporting can be
// checked exactly.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scene/script_engine.h"

namespace slv::test {

class FakeEngine : public scene::ScriptEngine {
 public:
  std::map<std::string, std::string> vars;
  int evaluations = 0, compiles = 0;
  int compile(const std::string& script) override {
    ++compiles;
    scripts_.push_back(trim(script));
    return static_cast<int>(scripts_.size()) - 1;
  }
  bool evaluate(int handle, std::string* result, std::string* error) override {
    ++evaluations;
    const std::string& s = scripts_.at(static_cast<size_t>(handle));
    auto it = vars.find(s);
    if (s == "fail" || it == vars.end()) {
      *error = "can't read \"" + s + "\"";
      return false;
    }
    *result = it->second;
    return true;
  }

 private:
  static std::string trim(const std::string& s) {
    size_t b = s.find_first_not_of(" \t\n"), e = s.find_last_not_of(" \t\n");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
  }
  std::vector<std::string> scripts_;
};

}  // namespace slv::test
