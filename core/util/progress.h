// Long work says how far it is, and can be stopped, without knowing who listens.
//
// The viewer installs a Listener around each evaluation (progress::Watch); a node names
// itself while it evaluates (progress::Subject); an algorithm names its stage and counts
// its items (progress::Stage). Stage::advance is a countdown in the common case: every
// few hundred calls it reads the clock, and once the work has run a quarter second it
// calls the listener every 40 ms. The viewer's listener pumps the windows' and the
// panels' events (so Tk stays live and Esc is read), draws a progress bar and returns
// false when the user cancelled: advance then throws Cancelled, which unwinds to the
// node (GeometryNode::refresh: its previous output stays) and to the scene
// (Scene::refresh: the rest of that frame's evaluation is skipped).
//
// Only the thread that installed the listener reports or cancels; stages that run on a
// helper thread (one half of a two-thread loop) are silent there, since an exception
// could not reach the evaluation from it. Code that throws Cancelled through a
// two-thread span must join the other thread on the way (util::joined_on_unwind).
#pragma once

#include <chrono>
#include <cstddef>
#include <exception>
#include <string>

namespace slv::progress {

// How far the work has come, as the listener sees it.
struct Report {
  std::string subject;   // "terrain oTerrain" (the innermost node evaluating), or ""
  std::string stage;     // "Delaunay triangulation (incremental, exhaustive location)"
  double fraction = -1;  // 0..1, or -1 when the stage has no count
  size_t done = 0, total = 0;
  double seconds = 0;    // since the Watch began
};

// Thrown by Stage::advance and poll() when the listener said stop.
struct Cancelled : std::exception {
  Report where;           // the last report before the stop
  bool reported = false;  // the innermost node said so already (outer ones stay quiet)
  const char* what() const noexcept override { return "cancelled"; }
};

class Listener {
 public:
  virtual ~Listener() = default;
  // Called on the watching thread, from inside the work. false cancels it.
  virtual bool on_progress(const Report& r) = 0;
};

// Installs `listener` on this thread for the Watch's lifetime. A Watch inside another
// (an evaluation started from a script the outer evaluation pumped) leaves the outer
// one in charge.
class Watch {
 public:
  explicit Watch(Listener* listener);
  ~Watch();
  Watch(const Watch&) = delete;
  Watch& operator=(const Watch&) = delete;

 private:
  bool owner_ = false;
};

// What is being evaluated (a node), for the reports made while it lives. Nested
// subjects (a container refreshing its pieces) report the innermost. The strings are
// the node's own (they outlive the Subject); the report's text is made only when a
// report is made, so a node evaluated every frame pays no allocation for it.
class Subject {
 public:
  Subject(const std::string& kind, const std::string& id);
  ~Subject();
  Subject(const Subject&) = delete;
  Subject& operator=(const Subject&) = delete;

 private:
  const Subject* outer_ = nullptr;
  const std::string *kind_, *id_;
  bool active_ = false;
  friend struct Access;
};

// One stage of an algorithm: `total` items (0 when unknown), advanced as they are done.
class Stage {
 public:
  Stage(const char* what, size_t total);
  ~Stage();
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;

  // Cheap: a null test and a countdown, except every kCheckEvery calls.
  void advance(size_t done) {
    if (!active_) return;
    done_ = done;
    if (--countdown_ <= 0) check();
  }

 private:
  void check();
  bool active_ = false;
  int countdown_ = 0;
  size_t done_ = 0, total_ = 0;
  const char* what_ = nullptr;
  const Stage* outer_ = nullptr;
  friend void poll();
};

// A point inside a long loop that has no stage of its own (checks the clock).
void poll();

// Whether a listener watches this thread (work may skip the bookkeeping otherwise).
bool watched();

// Tunables (tests shorten them): the quiet start, and the time between reports.
struct Timing {
  double first_report_s = 0.25;
  double interval_s = 0.04;
};
Timing& timing();

}  // namespace slv::progress
