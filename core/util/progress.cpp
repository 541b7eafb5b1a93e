#include "util/progress.h"

#include <algorithm>

namespace slv::progress {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kCheckEvery = 256;  // advance() calls between clock reads

// The watching thread's state; other threads have no listener and stay silent.
struct State {
  Listener* listener = nullptr;
  Clock::time_point start, last;
  const Subject* subject = nullptr;
  const Stage* stage = nullptr;
  bool reporting = false;  // inside the listener (it pumps events): no nested reports
};
thread_local State state;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

Timing& timing() {
  static Timing t;
  return t;
}

bool watched() { return state.listener != nullptr; }

Watch::Watch(Listener* listener) {
  if (state.listener || !listener) return;
  owner_ = true;
  state.listener = listener;
  state.start = state.last = Clock::now();
  state.subject = nullptr;
  state.stage = nullptr;
}

Watch::~Watch() {
  if (!owner_) return;
  state.listener = nullptr;
  state.stage = nullptr;
  state.subject = nullptr;
}

Subject::Subject(const std::string& kind, const std::string& id) : kind_(&kind), id_(&id) {
  if (!state.listener) return;
  active_ = true;
  outer_ = state.subject;
  state.subject = this;
}

Subject::~Subject() {
  if (active_ && state.subject == this) state.subject = outer_;
}

// Reads a Subject for the report (its fields are private to keep the RAII honest).
struct Access {
  static std::string name(const Subject* s) { return s ? *s->kind_ + " " + *s->id_ : std::string(); }
};

Stage::Stage(const char* what, size_t total) : countdown_(kCheckEvery), total_(total), what_(what) {
  if (!state.listener) return;
  active_ = true;
  outer_ = state.stage;
  state.stage = this;
}

Stage::~Stage() {
  if (active_ && state.stage == this) state.stage = outer_;
}

// The clock says whether to report; the listener whether to go on.
static void maybe_report(const char* what, size_t done, size_t total) {
  if (state.reporting || !state.listener) return;
  const Timing& t = timing();
  if (seconds_since(state.start) < t.first_report_s || seconds_since(state.last) < t.interval_s) return;
  Report r;
  r.subject = Access::name(state.subject);
  r.stage = what ? what : "";
  r.done = done;
  r.total = total;
  r.fraction = total > 0 ? std::min(1.0, double(done) / double(total)) : -1.0;
  r.seconds = seconds_since(state.start);
  state.reporting = true;
  bool go = true;
  try {
    go = state.listener->on_progress(r);
  } catch (...) {
    state.reporting = false;
    throw;
  }
  state.reporting = false;
  state.last = Clock::now();
  if (go) return;
  Cancelled c;
  c.where = std::move(r);
  throw c;
}

void Stage::check() {
  countdown_ = kCheckEvery;
  maybe_report(what_, done_, total_);
}

void poll() {
  const Stage* s = state.stage;
  if (s) maybe_report(s->what_, s->done_, s->total_);
  else maybe_report(nullptr, 0, 0);
}

}  // namespace slv::progress
