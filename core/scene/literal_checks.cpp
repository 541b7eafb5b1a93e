#include "scene/literal_checks.h"

#include <cmath>
#include <optional>
#include <string_view>

#include "slf/flags.h"
#include "scene/fields.h"
#include "slf/schema.h"

namespace slv::scene {
namespace {

// A flag field's literal values against the field's declared family.
size_t check_flag_value(const std::string& where, const slf::FieldSpec& spec, const slf::Field& f,
                        Diagnostics& diags) {
  if (!spec.family) return 0;
  size_t n = 0;
  for (const slf::Arg& a : f.args)
    for (const slf::Scalar& s : a.elems) {
      std::optional<double> v;
      if (s.kind == slf::Scalar::Kind::Number) v = s.number;
      else if (s.kind == slf::Scalar::Kind::Word) v = slf::constant_value(s.text);
      if (!v) continue;
      std::optional<std::string> problem = spec.family->problem(*v, where, f.name, s.text.empty() ? std::to_string(*v) : s.text);
      if (!problem) continue;
      diags.warning_once(s.loc, *problem);
      ++n;
    }
  return n;
}

size_t check_arg(const std::string& where, const slf::ArgShape& shape, const slf::Arg& arg,
                 const std::string& what, Diagnostics& diags) {
  if (shape.type != slf::ValueType::Number && shape.type != slf::ValueType::Flag) return 0;
  if (shape.keyword_ok) return 0;  // a word is a value here (crosssection's `type circle`)
  size_t n = 0;
  for (const slf::Scalar& s : arg.elems) {
    // (SLF_NULL and SLF_INHERIT have no numeric value but are written where flags go.)
    if (s.kind != slf::Scalar::Kind::Word || is_null_word(s.text)) continue;
    if (slf::constant_value(s.text)) continue;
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
  // An instance in a file has no id of its own: it is named by the node it instances.
  std::string name = st.id;
  if (name.empty() && st.keyword == "instance" && !st.positional.empty() && !st.positional[0].elems.empty())
    name = st.positional[0].elems[0].text;
  const std::string where = outer + (outer.empty() ? "" : ", ") + st.keyword + (name.empty() ? "" : " " + name);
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
    n += check_flag_value(where, *fs, f, diags);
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
