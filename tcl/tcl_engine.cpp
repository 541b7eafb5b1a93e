#include "tcl/tcl_engine.h"

#include "tcl/session.h"

namespace slv::tcl {

TclEngine::~TclEngine() {
  for (Tcl_Obj* o : scripts_) Tcl_DecrRefCount(o);
}

int TclEngine::compile(const std::string& raw) {
  std::string script = tcl_text(raw);
  Tcl_Obj* o = Tcl_NewStringObj(script.data(), static_cast<int>(script.size()));
  Tcl_IncrRefCount(o);
  scripts_.push_back(o);
  return static_cast<int>(scripts_.size()) - 1;
}

bool TclEngine::evaluate(int handle, std::string* result, std::string* error) {
  if (handle < 0 || static_cast<size_t>(handle) >= scripts_.size()) {
    if (error) *error = "internal: unknown script handle";
    return false;
  }
  // Global scope (uplevel #0), as the spec says dynamic values are evaluated.
  int code;
  if (pass_) {
    code = Tcl_EvalObjEx(interp_, scripts_[static_cast<size_t>(handle)], TCL_EVAL_GLOBAL);
  } else {
    TimeLimit limit(interp_, seconds_);
    code = Tcl_EvalObjEx(interp_, scripts_[static_cast<size_t>(handle)], TCL_EVAL_GLOBAL);
  }
  if (code != TCL_OK) {
    const bool timed_out = Tcl_LimitExceeded(interp_);
    if (error) {
      *error = Tcl_GetStringResult(interp_);
      if (timed_out) *error += limit_note(seconds_);
    }
    // The deadline is spent: the pass's remaining values get one of their own (inside
    // an outer script's limit this is a no-op, and they fail with that script).
    if (timed_out && pass_) {
      pass_.reset();
      pass_.emplace(interp_, seconds_);
    }
    Tcl_ResetResult(interp_);
    return false;
  }
  if (result) *result = Tcl_GetStringResult(interp_);
  return true;
}

}  // namespace slv::tcl
