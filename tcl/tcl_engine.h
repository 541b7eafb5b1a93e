// scene::ScriptEngine on a Tcl interpreter: every registered script keeps its own
// Tcl_Obj, so Tcl compiles it to bytecode once and reuses it every frame.
#pragma once

#include <string>
#include <vector>

#include <tcl.h>

#include "scene/script_engine.h"

namespace slv::tcl {

class TclEngine : public scene::ScriptEngine {
 public:
  explicit TclEngine(Tcl_Interp* interp) : interp_(interp) {}
  ~TclEngine() override;
  int compile(const std::string& script) override;
  bool evaluate(int handle, std::string* result, std::string* error) override;

 private:
  Tcl_Interp* interp_;
  std::vector<Tcl_Obj*> scripts_;
};

}  // namespace slv::tcl
