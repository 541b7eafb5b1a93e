// scene::ScriptEngine on a Tcl interpreter: every registered script keeps its own
// Tcl_Obj, so Tcl compiles it to bytecode once and reuses it every frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <tcl.h>

#include "scene/script_engine.h"
#include "tcl/time_limit.h"

namespace slv::tcl {

class TclEngine : public scene::ScriptEngine {
 public:
  // Evaluations may run `seconds` (tcl/time_limit.h): within a pass, all of them until
  // one runs out of time (the rest then get `seconds` again), else each on its own.
  // (A limit per script would double a dynamic value's cost.)
  TclEngine(Tcl_Interp* interp, double seconds) : interp_(interp), seconds_(seconds) {}
  ~TclEngine() override;
  int compile(const std::string& script) override;
  bool evaluate(int handle, std::string* result, std::string* error) override;
  void begin_pass() override { pass_.emplace(interp_, seconds_); }
  void end_pass() override { pass_.reset(); }

 private:
  Tcl_Interp* interp_;
  double seconds_;
  std::optional<TimeLimit> pass_;  // the current pass's deadline
  std::vector<Tcl_Obj*> scripts_;
};

}  // namespace slv::tcl
