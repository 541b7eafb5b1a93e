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
  // Each evaluation may run `seconds` (tcl/time_limit.h).
  TclEngine(Tcl_Interp* interp, double seconds) : interp_(interp), seconds_(seconds) {}
  ~TclEngine() override;
  int compile(const std::string& script) override;
  bool evaluate(int handle, std::string* result, std::string* error) override;

 private:
  Tcl_Interp* interp_;
  double seconds_;
  std::vector<Tcl_Obj*> scripts_;
};

}  // namespace slv::tcl
