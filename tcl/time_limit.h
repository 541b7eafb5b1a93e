// A deadline on a Tcl interpreter for one evaluation, so that no script the scene runs
// (an endless `while 1 {}` in a tclinit, a dynamic value or a slider callback) can hang
// the viewer: past it Tcl stops the script with "time limit exceeded", which `catch`
// cannot swallow, and the caller reports it like any Tcl error.
#pragma once

#include <cstdio>
#include <string>

#include <tcl.h>

namespace slv::tcl {

// Seconds each kind of evaluation may run (SessionOptions::limits). Generous: every
// corpus scene loads, tclinit included, in a small fraction of them (`--check`). Tests
// make them short.
struct TclLimits {
  double tclinit = 60.0;
  double tclupdate = 10.0;
  double dynamic_value = 2.0;
  double events = 10.0;  // Tk callbacks, per process_events
};

// ": it ran longer than N s (an endless loop?) and was stopped", appended to Tcl's
// "time limit exceeded" in our messages.
inline std::string limit_note(double seconds) {
  char buf[96];
  std::snprintf(buf, sizeof buf, ": it ran longer than %g s (an endless loop?) and was stopped", seconds);
  return buf;
}

// Sets the deadline now + seconds for its lifetime. Inside another limit (a tclinit
// running `slide frames`, which runs tclupdate blocks, dynamic values and events) it
// leaves the outer deadline alone: setting or resetting a limit clears Tcl's "exceeded"
// state, which would let the outer script's C++ loop run on after its deadline.
class TimeLimit {
 public:
  TimeLimit(Tcl_Interp* interp, double seconds) : interp_(interp) {
    nested_ = Tcl_LimitTypeEnabled(interp, TCL_LIMIT_TIME);
    if (nested_) return;
    Tcl_Time t;
    Tcl_GetTime(&t);
    const long whole = static_cast<long>(seconds);
    t.sec += whole;
    t.usec += static_cast<long>((seconds - double(whole)) * 1e6);
    if (t.usec >= 1000000) {
      t.sec += 1;
      t.usec -= 1000000;
    }
    Tcl_LimitSetTime(interp, &t);
    Tcl_LimitTypeSet(interp, TCL_LIMIT_TIME);
  }
  ~TimeLimit() {
    if (!nested_) Tcl_LimitTypeReset(interp_, TCL_LIMIT_TIME);
  }
  TimeLimit(const TimeLimit&) = delete;
  TimeLimit& operator=(const TimeLimit&) = delete;

 private:
  Tcl_Interp* interp_;
  bool nested_ = false;
};

}  // namespace slv::tcl
