#include "scene/slot.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "scene/field_values.h"
#include "slf/flags.h"

namespace slv::scene {

namespace {
enum class NumberText { Finite, NonFinite, NotANumber };

// What `text` is as a number: finite (its value in *out), a number that is not finite
// (Tcl's "Inf", "-Inf" and "NaN", out-of-range decimals), or no number at all.
NumberText classify_number(const std::string& text, double* out) {
  size_t b = text.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return NumberText::NotANumber;
  size_t e = text.find_last_not_of(" \t\r\n");
  std::string t = text.substr(b, e - b + 1);
  if (auto c = slf::constant_value(t)) {
    *out = *c;
    return NumberText::Finite;
  }
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return NumberText::NotANumber;
  if (!std::isfinite(v)) return NumberText::NonFinite;
  *out = v;
  return NumberText::Finite;
}
}  // namespace

bool parse_number(const std::string& text, double* out) {
  return classify_number(text, out) == NumberText::Finite;
}

Slot make_slot(const slf::Scalar& s) {
  Slot slot;
  slot.source = s;
  switch (s.kind) {
    case slf::Scalar::Kind::Number:
      slot.number = s.number;
      slot.has_number = true;
      slot.text = std::to_string(s.number);
      break;
    case slf::Scalar::Kind::Word:
    case slf::Scalar::Kind::String:
      slot.text = s.text;
      slot.has_number = parse_number(s.text, &slot.number);
      break;
    case slf::Scalar::Kind::Dynamic:
    case slf::Scalar::Kind::Macro:
      break;  // valued on evaluation
  }
  return slot;
}

Slot make_number_slot(double v) {
  slf::Scalar s;
  s.kind = slf::Scalar::Kind::Number;
  s.number = v;
  return make_slot(s);
}

std::vector<Slot> make_coordinate_slots(const std::vector<slf::Scalar>& elems, const std::string& what,
                                        Diagnostics& diags) {
  std::vector<Slot> out;
  for (const slf::Scalar& e : elems) {
    Slot s = make_slot(e);
    s.max_abs = kMaxCoordinate;
    if (s.has_number && std::fabs(s.number) > kMaxCoordinate) {
      diags.error_once(e.loc, what + ": coordinate " + e.text + " is beyond +-1e18, the range slideview draws; using " +
                             (s.number > 0 ? "1e18" : "-1e18"));
      s.number = std::copysign(kMaxCoordinate, s.number);
    }
    out.push_back(std::move(s));
  }
  return out;
}

void SlotTable::compile(ScriptEngine& engine, Diagnostics& diags) {
  ScriptPass pass(engine);
  for (Slot* s : slots_) {
    if (s->handle >= 0) continue;
    s->handle = engine.compile(s->source.text);
    if (s->source.kind == slf::Scalar::Kind::Macro) eval_one(*s, engine, diags);
  }
  report_flag_values(diags);
}

void SlotTable::report_flag_values(Diagnostics& diags) {
  for (FieldValues* f : flag_owners_) f->report_flag_values(diags);
}

bool SlotTable::eval_one(Slot& s, ScriptEngine& engine, Diagnostics& diags) {
  // A failing value keeps its last good value and is reported once, until it succeeds
  // again: "<lead>dynamic value {script}<problem> (keeping the last good value)".
  auto keep_last = [&](const char* lead, const std::string& problem) {
    if (!s.reported) {
      const std::string what = s.source.kind == slf::Scalar::Kind::Macro ? "macro" : "dynamic value";
      diags.error(s.source.loc,
                  lead + what + " {" + s.source.text + "}" + problem + " (keeping the last good value)");
      s.reported = true;
    }
    return false;
  };
  std::string result, error;
  if (!engine.evaluate(s.handle, &result, &error)) return keep_last("Tcl error in ", ": " + error);
  if (result == s.text && s.version > 1) {  // unchanged (and so already accepted): most frames
    s.reported = false;
    return false;
  }
  double v = 0.0;
  const NumberText kind = classify_number(result, &v);
  // An infinity or NaN, or a coordinate past the drawable range, would reach the
  // geometry and silently spoil the picture (NaN normals, an infinite bounding box): an
  // error of the script, handled as one.
  if (kind == NumberText::NonFinite) return keep_last("", " gave '" + result + "', not a finite number");
  if (kind == NumberText::Finite && s.max_abs > 0 && std::fabs(v) > s.max_abs)
    return keep_last("", " gave " + result + ", beyond +-1e18, the range slideview draws");
  s.reported = false;
  const bool numeric = kind == NumberText::Finite;
  bool changed = result != s.text || numeric != s.has_number || (numeric && v != s.number);
  s.text = std::move(result);
  s.has_number = numeric;
  if (numeric) s.number = v;
  if (changed) ++s.version;
  return changed;
}

size_t SlotTable::evaluate(ScriptEngine& engine, Diagnostics& diags) {
  size_t changed = 0;
  ScriptPass pass(engine);
  for (Slot* s : slots_)
    if (s->source.kind == slf::Scalar::Kind::Dynamic && s->handle >= 0)
      changed += eval_one(*s, engine, diags) ? 1 : 0;
  if (changed) report_flag_values(diags);
  return changed;
}

}  // namespace slv::scene
