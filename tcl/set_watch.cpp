#include "tcl/set_watch.h"

namespace slv::tcl {

namespace {

constexpr int kFlags = TCL_GLOBAL_ONLY | TCL_TRACE_READS | TCL_TRACE_WRITES;

char* OnAccess(ClientData cd, Tcl_Interp*, const char*, const char* name2, int flags) {
  auto& e = *static_cast<SetWatch::Entry*>(cd);
  if (e.paused && *e.paused) return nullptr;
  // A whole-array trace fires for every element: only ours counts.
  if (!e.elem.empty() && (!name2 || e.elem != name2)) return nullptr;
  const bool read = (flags & TCL_TRACE_READS) != 0;
  if (e.after) {
    if (read) e.read_after = true;
  } else if (read) {
    if (!e.init_read && !e.init_wrote) e.init_read_first = true;
    e.init_read = true;
  } else {
    if (!e.init_read) e.init_wrote = true;
  }
  return nullptr;
}

}  // namespace

SetWatch::~SetWatch() {
  for (auto& e : entries_) untrace(*e);
}

void SetWatch::trace(Entry& e, const std::string& var) {
  untrace(e);
  e.var = var;
  e.traced = Tcl_TraceVar2(interp_, var.c_str(), nullptr, kFlags, OnAccess, &e) == TCL_OK;
}

void SetWatch::untrace(Entry& e) {
  // Harmless when the scene unset the variable (Tcl removed the trace then).
  if (e.traced) Tcl_UntraceVar2(interp_, e.var.c_str(), nullptr, kFlags, OnAccess, &e);
  e.traced = false;
}

void SetWatch::watch(const std::string& name, const std::string& value) {
  auto e = std::make_unique<Entry>();
  e->name = name;
  e->value = value;
  e->paused = &paused_;
  std::string var = name;
  const size_t open = name.find('(');
  if (open != std::string::npos && open > 0 && name.back() == ')') {
    var = name.substr(0, open);
    e->elem = name.substr(open + 1, name.size() - open - 2);
  }
  trace(*e, var);
  entries_.push_back(std::move(e));
}

void SetWatch::applied() {
  // Traced afresh: tclinit may have unset and remade the array (Tcl then dropped the
  // trace with the variable).
  for (auto& e : entries_) {
    e->after = true;
    trace(*e, e->elem.empty() ? e->name : e->name.substr(0, e->name.find('(')));
  }
}

void SetWatch::forget(const std::string& name) {
  for (auto it = entries_.begin(); it != entries_.end();)
    if ((*it)->name == name) {
      untrace(**it);
      it = entries_.erase(it);
    } else {
      ++it;
    }
}

bool SetWatch::read_first_by_init(const std::string& name) const {
  for (const auto& e : entries_)
    if (e->name == name && e->init_read_first) return true;
  return false;
}

std::vector<std::string> SetWatch::unread() {
  std::vector<std::string> out;
  for (auto& e : entries_) {
    untrace(*e);
    if (e->read_after) continue;
    // A plain variable was set before tclinit as well: if tclinit read it first, the
    // value took effect there.
    if (e->elem.empty() && e->init_read_first) continue;
    const std::string head = "--set " + e->name + "=" + e->value + ": nothing read " + e->name + " after it was set";
    if (e->init_read_first)
      out.push_back(head + " (a tclinit reads it before --set applies: use --define " + e->name + "=" + e->value + ")");
    else if (e->init_read)
      out.push_back(head + " (the scene's tclinit sets it and reads it there, before --set applies)");
    else
      out.push_back(head + " (no dynamic value, tclupdate block, panel or trace read it in the first frame)");
  }
  entries_.clear();
  return out;
}

}  // namespace slv::tcl
