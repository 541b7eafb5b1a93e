#include "scene/literal_checks.h"

#include <cmath>
#include <optional>
#include <string_view>

#include "scene/constants.h"
#include "scene/fields.h"
#include "slf/schema.h"

namespace slv::scene {
namespace {

// The values a flag field may take, where a field name means one family wherever it
// appears (or in one statement). Fields whose out-of-range values the nodes already
// report (subdivision, offset and terrain `type`, terrain `voronoi`) are not listed.
struct FlagFamily {
  std::string_view statement;  // "" = any statement
  std::string_view field;
  int lo, hi;
  std::string_view names;
};
constexpr FlagFamily kFlagFamilies[] = {
    {"", "shading", 0, 4, "SLF_INHERIT, SLF_WIRE, SLF_FLAT, SLF_GOURAUD, SLF_PHONG"},
    {"", "solid", 0, 1, "SLF_SOLID, SLF_HOLLOW"},
    {"", "lod", 0, 3, "SLF_OFF, SLF_BOUND, SLF_EDGES, SLF_FULL"},
    {"", "accuracy", 0, 2, "SLF_FLOAT_NAIVE, SLF_FLOAT, SLF_EXACT"},
    {"", "interpolateboundary", 0, 2, "0 (none), 1 (edges), 2 (edges and corners)"},
    {"camera", "projection", 0, 1, "SLF_PARALLEL, SLF_PERSPECTIVE"},
    {"light", "type", 0, 3, "SLF_AMBIENT, SLF_DIRECTIONAL, SLF_POINT, SLF_SPOT"},
    {"vertexproperty", "type", 0, 1, "SLF_VERTEX_SMOOTH, SLF_VERTEX_CORNER"},
};

size_t check_flag_value(const std::string& where, const slf::Statement& st, const slf::Field& f,
                        Diagnostics& diags) {
  for (const FlagFamily& fam : kFlagFamilies) {
    if (fam.field != f.name || (!fam.statement.empty() && fam.statement != st.keyword)) continue;
    size_t n = 0;
    for (const slf::Arg& a : f.args)
      for (const slf::Scalar& s : a.elems) {
        std::optional<double> v;
        if (s.kind == slf::Scalar::Kind::Number) v = s.number;
        else if (s.kind == slf::Scalar::Kind::Word) v = constant_value(s.text);
        if (!v || (std::trunc(*v) == *v && *v >= fam.lo && *v <= fam.hi)) continue;
        diags.warning_once(s.loc, where + ": " + f.name + " " + (s.text.empty() ? std::to_string(*v) : s.text) +
                                 " is not one of " + std::string(fam.names) + " (" + std::to_string(fam.lo) +
                                 "-" + std::to_string(fam.hi) + ")");
        ++n;
      }
    return n;
  }
  return 0;
}

size_t check_arg(const std::string& where, const slf::ArgShape& shape, const slf::Arg& arg,
                 const std::string& what, Diagnostics& diags) {
  if (shape.type != slf::ValueType::Number && shape.type != slf::ValueType::Flag) return 0;
  if (shape.keyword_ok) return 0;  // a word is a value here (crosssection's `type circle`)
  size_t n = 0;
  for (const slf::Scalar& s : arg.elems) {
    // (SLF_NULL and SLF_INHERIT have no numeric value but are written where flags go.)
    if (s.kind != slf::Scalar::Kind::Word || is_null_word(s.text)) continue;
    if (constant_value(s.text)) continue;
    diags.error_once(s.loc, where + ": " + what + ": expected " +
                           (shape.type == slf::ValueType::Number ? "a number" : "a flag") +
                           " but found the word '" + s.text + "', which is no SLF_ constant (read as 0)");
    ++n;
  }
  return n;
}

// `where` names the statement for the message: "point a", "mesh m, vertex v".
size_t check(const slf::Statement& st, const slf::StatementSpec& spec, const std::string& outer,
             Diagnostics& diags) {
  if (!spec.implemented) return 0;  // kept, not read: nothing is read as 0
  const std::string where = outer + (outer.empty() ? "" : ", ") + st.keyword + (st.id.empty() ? "" : " " + st.id);
  size_t n = 0;
  for (size_t i = 0; i < st.positional.size() && !spec.positional.empty(); ++i) {
    const slf::ArgShape& shape = spec.positional[std::min(i, spec.positional.size() - 1)];
    n += check_arg(where, shape, st.positional[i], "argument " + std::to_string(i + 1), diags);
  }
  for (const slf::Field& f : st.fields) {
    const slf::FieldSpec* fs = spec.field(f.name);
    if (!fs || fs->args.empty()) continue;
    for (size_t i = 0; i < f.args.size(); ++i)
      n += check_arg(where, fs->shape(int(i)), f.args[i], "field '" + f.name + "'", diags);
    n += check_flag_value(where, st, f, diags);
  }
  for (const slf::Statement& c : st.children)
    if (const slf::StatementSpec* cs = spec.child(c.keyword)) n += check(c, *cs, where, diags);
  return n;
}

}  // namespace

size_t check_literals(const slf::Statement& st, Diagnostics& diags) {
  const slf::StatementSpec* spec = slf::find_statement(st.keyword);
  return spec ? check(st, *spec, "", diags) : 0;
}

}  // namespace slv::scene
