// A deadline on a Tcl interpreter for one evaluation, so that no script the scene runs
// (an endless `while 1 {}` in a tclinit, a dynamic value or a slider callback) can hang
// the viewer: past it Tcl stops the script with "time limit exceeded", which `catch`
// cannot swallow, and the caller reports it like any Tcl error.
#pragma once

#include <string>

#include <tcl.h>

namespace slv::tcl {

// Seconds each kind of evaluation may run (SessionOptions::limits). Generous: real
// tclinit blocks that build thousands of points take well under a second (the corpus:
// at most ~2 s). Tests make them short.
struct TclLimits {
  double tclinit = 60.0;
  double tclupdate = 10.0;
  double dynamic_value = 2.0;
  double events = 10.0;  // Tk callbacks, per process_events
};

// " : it ran longer than N s (an endless loop?) and was stopped", for the message.
std::string limit_note(double seconds);

// Sets the deadline now + seconds for its lifetime. Nested limits (a tclinit running
// `slide frames`, which evaluates dynamic values) never extend an outer deadline, and
// the outer one is restored on the way out.
class TimeLimit {
 public:
  TimeLimit(Tcl_Interp* interp, double seconds) : interp_(interp) {
    outer_ = Tcl_LimitTypeEnabled(interp, TCL_LIMIT_TIME);
    if (outer_) Tcl_LimitGetTime(interp, &outer_time_);
    Tcl_Time t;
    Tcl_GetTime(&t);
    const long whole = static_cast<long>(seconds);
    t.sec += whole;
    t.usec += static_cast<long>((seconds - double(whole)) * 1e6);
    if (t.usec >= 1000000) {
      t.sec += 1;
      t.usec -= 1000000;
    }
    if (outer_ && (outer_time_.sec < t.sec || (outer_time_.sec == t.sec && outer_time_.usec < t.usec)))
      t = outer_time_;
    Tcl_LimitSetTime(interp, &t);
    Tcl_LimitTypeSet(interp, TCL_LIMIT_TIME);
  }
  ~TimeLimit() {
    if (outer_) {
      Tcl_LimitSetTime(interp_, &outer_time_);
    } else {
      Tcl_LimitTypeReset(interp_, TCL_LIMIT_TIME);
    }
  }
  TimeLimit(const TimeLimit&) = delete;
  TimeLimit& operator=(const TimeLimit&) = delete;

 private:
  Tcl_Interp* interp_;
  bool outer_ = false;
  Tcl_Time outer_time_{};
};

}  // namespace slv::tcl
