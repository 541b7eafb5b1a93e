// A Slot is one scalar of a node's field: a literal, or a Tcl script evaluated every
// frame (dynamic) or once after tclinit (macro). Nodes read slots; the scene's
// SlotTable evaluates every dynamic slot once per frame and bumps its version when the
// value changed, which is what dirty tracking is built on.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/script_engine.h"
#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::scene {

struct Slot {
  slf::Scalar source;      // what was written
  double number = 0.0;     // current value as a number (flags resolved to their value)
  std::string text;        // current value as text (ids, strings, raw Tcl result)
  bool has_number = false; // the current text is numeric or a known flag
  int handle = -1;         // script handle (dynamic, macro), -1 for literals
  uint64_t version = 1;    // bumps whenever the value changes
  bool reported = false;   // the last error was reported (report once)

  bool is_dynamic() const { return source.kind == slf::Scalar::Kind::Dynamic; }
  bool is_script() const { return handle >= 0 || !source.is_literal(); }
  int as_int() const { return static_cast<int>(number); }
  bool as_bool() const { return number != 0.0; }
};

// Makes a slot from a parsed scalar. Literal numbers and flag words get their value
// now; scripts get a value when evaluated.
Slot make_slot(const slf::Scalar& s);
Slot make_number_slot(double v);

// Parses a Tcl result or a literal word as a number: a decimal number, or an SLF_
// constant name (also "$SLF_NAME"). Returns false if neither.
bool parse_number(const std::string& text, double* out);

// Every scripted slot of the scene, evaluated together once per frame.
class SlotTable {
 public:
  void clear() { slots_.clear(); }
  void add(Slot* s) { if (s->is_script()) slots_.push_back(s); }
  size_t size() const { return slots_.size(); }

  // Registers scripts with the engine (first time) and evaluates macros once.
  void compile(ScriptEngine& engine, Diagnostics& diags);
  // Evaluates every dynamic slot; returns how many changed value. A failing script
  // keeps its last good value and is reported once (until it succeeds again).
  size_t evaluate(ScriptEngine& engine, Diagnostics& diags);

 private:
  bool eval_one(Slot& s, ScriptEngine& engine, Diagnostics& diags);
  std::vector<Slot*> slots_;
};

}  // namespace slv::scene
