// Did anything take the values of --set? For each `--set NAME=VALUE`, Tcl read traces
// (Tcl_TraceVar, TCL_TRACE_READS) record who reads the variable:
//   1. watch() before the tclinit blocks: reads and writes by tclinit (a plain
//      variable was already set there, an element's array may not exist yet, so the
//      whole array is traced: Tcl keeps traces on a variable that does not exist yet);
//   2. applied() once --set has written its values after tclinit: from then on any read
//      counts (a dynamic value, a tclupdate block, a panel widget or a Tcl trace);
//   3. unread() after the first frame: the names nothing read, each with the reason,
//      and every trace is removed.
// A plain variable read by tclinit before tclinit wrote it took the --set value (it was
// set before tclinit too), so it is not reported.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <tcl.h>

namespace slv::tcl {

class SetWatch {
 public:
  explicit SetWatch(Tcl_Interp* interp) : interp_(interp) {}
  ~SetWatch();
  SetWatch(const SetWatch&) = delete;
  SetWatch& operator=(const SetWatch&) = delete;

  // NAME or ARR(ELEM), as given to --set, with the value (for the message).
  void watch(const std::string& name, const std::string& value);
  void applied();
  // While paused, reads and writes are not the scene's (the viewer copying every
  // variable for a later reload) and are not counted.
  void pause(bool paused) { paused_ = paused; }
  // Stops watching NAME (already reported otherwise).
  void forget(const std::string& name);
  // A tclinit block read NAME before it wrote it (`info exists` counts: Tcl runs read
  // traces for it), e.g. `if {[info exists cfg(k)]} ...`: --define would reach it.
  bool read_first_by_init(const std::string& name) const;
  // One warning text per --set nothing read after it was set, e.g. "--set iPoints=100:
  // nothing read iPoints after it was set (...)". Removes the traces; call once.
  std::vector<std::string> unread();

  struct Entry {
    std::string name, value, var, elem;  // var: the traced variable; elem: "" for a plain one
    bool after = false;                  // past applied()
    bool read_after = false;
    bool init_wrote = false;             // tclinit wrote it before any read there
    bool init_read_first = false;        // tclinit read it before writing it
    bool init_read = false;
    bool traced = false;
    const bool* paused = nullptr;        // the watch's pause flag
  };

 private:
  void trace(Entry& e, const std::string& var);
  void untrace(Entry& e);

  Tcl_Interp* interp_;
  bool paused_ = false;
  std::vector<std::unique_ptr<Entry>> entries_;  // stable addresses: trace client data
};

}  // namespace slv::tcl
