// A Slot is one scalar of a node's field: a literal, or a Tcl script evaluated every
// frame (dynamic) or once after tclinit (macro). Nodes read slots; the scene's
// SlotTable evaluates every dynamic slot once per frame and bumps its version when the
// value changed, which is what dirty tracking is built on.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "scene/script_engine.h"
#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::scene {

// Combines versions into one signature (order-sensitive).
inline uint64_t mix(uint64_t h, uint64_t v) {
  return (h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2))) * 0xff51afd7ed558ccdull;
}

struct Slot {
  slf::Scalar source;      // what was written
  double number = 0.0;     // current value as a number (flags resolved to their value)
  std::string text;        // current value as text (ids, strings, raw Tcl result)
  bool has_number = false; // the current text is numeric or a known flag
  int handle = -1;         // script handle (dynamic, macro), -1 for literals
  uint64_t version = 1;    // bumps whenever the value changes
  bool reported = false;   // the last error was reported (report once)
  double max_abs = 0.0;    // > 0: values beyond +-max_abs are errors (coordinates)

  bool is_dynamic() const { return source.kind == slf::Scalar::Kind::Dynamic; }
  bool is_script() const { return handle >= 0 || !source.is_literal(); }
  // Truncated toward 0 and clamped to int's range (a cast of 1e300 would be undefined).
  int as_int() const {
    if (!(number > -2147483648.0)) return number != number ? 0 : std::numeric_limits<int>::min();
    if (!(number < 2147483648.0)) return std::numeric_limits<int>::max();
    return static_cast<int>(number);
  }
  bool as_bool() const { return number != 0.0; }
};

// Makes a slot from a parsed scalar. Literal numbers and flag words get their value
// now; scripts get a value when evaluated.
Slot make_slot(const slf::Scalar& s);
Slot make_number_slot(double v);

// The largest coordinate slideview accepts: the renderer works in floats and squares
// coordinates (lengths, normals), and 1e18^2 is still well inside float range, while
// a script gone astray (exp(500) = 1e217) would draw infinities and NaN normals.
inline constexpr double kMaxCoordinate = 1e18;

// Makes the slots of a point's or vertex's coordinates: literals beyond
// kMaxCoordinate are reported (at the literal) and clamped; dynamic values beyond it
// are errors that keep the last good value (SlotTable::evaluate).
// `what` names the owner in messages ("point b").
std::vector<Slot> make_coordinate_slots(const std::vector<slf::Scalar>& elems, const std::string& what,
                                        Diagnostics& diags);

// Parses a Tcl result or a literal word as a number: a decimal number, or an SLF_
// constant name (also "$SLF_NAME"). Returns false if neither.
bool parse_number(const std::string& text, double* out);

// Every scripted slot of the scene, evaluated together once per frame.
class FieldValues;

class SlotTable {
 public:
  void clear() {
    slots_.clear();
    flag_owners_.clear();
  }
  void add(Slot* s) { if (s->is_script()) slots_.push_back(s); }
  // Fields whose dynamic flag values are range-checked after each evaluation.
  void add_flag_owner(FieldValues* f) { flag_owners_.push_back(f); }
  size_t size() const { return slots_.size(); }

  // Registers scripts with the engine (first time) and evaluates macros once.
  void compile(ScriptEngine& engine, Diagnostics& diags);
  // Evaluates every dynamic slot; returns how many changed value. A failing script
  // keeps its last good value and is reported once (until it succeeds again).
  size_t evaluate(ScriptEngine& engine, Diagnostics& diags);

 private:
  bool eval_one(Slot& s, ScriptEngine& engine, Diagnostics& diags);
  void report_flag_values(Diagnostics& diags);
  std::vector<Slot*> slots_;
  std::vector<FieldValues*> flag_owners_;
};

}  // namespace slv::scene
