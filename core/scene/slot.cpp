#include "scene/slot.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "scene/constants.h"

namespace slv::scene {

bool parse_number(const std::string& text, double* out) {
  size_t b = text.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return false;
  size_t e = text.find_last_not_of(" \t\r\n");
  std::string t = text.substr(b, e - b + 1);
  if (t.empty()) return false;
  if (auto c = constant_value(t)) {
    *out = *c;
    return true;
  }
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return false;
  if (errno == ERANGE && std::isinf(v)) return false;
  if (std::isnan(v)) return false;
  *out = v;
  return true;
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

void SlotTable::compile(ScriptEngine& engine, Diagnostics& diags) {
  for (Slot* s : slots_) {
    if (s->handle >= 0) continue;
    s->handle = engine.compile(s->source.text);
    if (s->source.kind == slf::Scalar::Kind::Macro) eval_one(*s, engine, diags);
  }
}

bool SlotTable::eval_one(Slot& s, ScriptEngine& engine, Diagnostics& diags) {
  std::string result, error;
  if (!engine.evaluate(s.handle, &result, &error)) {
    if (!s.reported) {
      std::string what = s.source.kind == slf::Scalar::Kind::Macro ? "macro" : "dynamic value";
      diags.error(s.source.loc, "Tcl error in " + what + " {" + s.source.text +
                                    "}: " + error + " (keeping the last good value)");
      s.reported = true;
    }
    return false;
  }
  s.reported = false;
  if (result == s.text && s.version > 1) return false;
  double v = 0.0;
  bool numeric = parse_number(result, &v);
  bool changed = result != s.text || numeric != s.has_number || (numeric && v != s.number);
  s.text = std::move(result);
  s.has_number = numeric;
  if (numeric) s.number = v;
  if (changed) ++s.version;
  return changed;
}

size_t SlotTable::evaluate(ScriptEngine& engine, Diagnostics& diags) {
  size_t changed = 0;
  for (Slot* s : slots_)
    if (s->source.kind == slf::Scalar::Kind::Dynamic && s->handle >= 0)
      changed += eval_one(*s, engine, diags) ? 1 : 0;
  return changed;
}

}  // namespace slv::scene
