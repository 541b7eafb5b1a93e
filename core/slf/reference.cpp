#include "slf/reference.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

#include "slf/schema.h"

namespace slv::slf {

namespace {

// The fields every geometry node takes, written once at the top.
const std::vector<std::string_view> kCommon = {"texture", "solid", "surface", "shading", "lod", "ribbegin", "ribend"};

bool has_common(const StatementSpec& s) {
  for (std::string_view n : kCommon)
    if (!s.field(n)) return false;
  return true;
}

std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string arg_text(const ArgShape& a) {
  if (!a.doc_name.empty()) return std::string(a.doc_name);
  std::string t = a.describe();
  if (a.scalar_ok) t += " (or a bare value)";
  return t;
}

std::string arguments(const FieldSpec& f) {
  std::string out;
  for (int i = 0; i < f.max_args; ++i) {
    std::string a = arg_text(f.shape(i));
    if (i >= f.min_args) a = "[" + a + "]";
    out += (out.empty() ? "" : " ") + a;
    if (i + 1 >= static_cast<int>(f.args.size()) && f.max_args > static_cast<int>(f.args.size())) {
      out += " ... (up to " + std::to_string(f.max_args) + ")";
      break;
    }
  }
  if (f.family) out += ": " + f.family->describe();
  if (f.repeats && f.role != Role::Transform) out += "; may be repeated";
  return out;
}

std::string default_text(const FieldSpec& f) {
  if (f.defaults.empty()) return f.optional ? "absent: made by the node" : "—";
  if (f.family && f.defaults.size() == 1) {
    std::string_view name = f.family->name_of(f.defaults[0]);
    if (!name.empty()) return "`" + std::string(name) + "`";
  }
  std::string out;
  for (double v : f.defaults) out += (out.empty() ? "" : " ") + number_text(v);
  return f.defaults.size() > 1 ? "( " + out + " )" : out;
}

const char* role_text(Role r) {
  switch (r) {
    case Role::Topology: return "rebuilds the topology";
    case Role::Geometry: return "moves positions only";
    case Role::View: return "a redraw only";
    case Role::Frame: return "read where used";
    case Role::Kept: return "kept, no effect (warns)";
    case Role::Transform: return "applied in written order";
  }
  return "";
}

std::string form(const StatementSpec& s, const std::string& keywords) {
  std::string t = keywords;
  if (s.has_id) t += " ID";
  for (const ArgShape& a : s.positional) t += " " + arg_text(a);
  t += " ... " + std::string(s.end_keyword());
  if (s.end_keywords.size() > 1) t += " (or " + std::string(s.end_keywords[1]) + ")";
  return t;
}

void fields_table(std::ostringstream& o, const StatementSpec& s) {
  const bool common = s.category != Category::Part && has_common(s);
  std::vector<const FieldSpec*> own;
  for (const FieldSpec& f : s.fields)
    if (!common || std::find(kCommon.begin(), kCommon.end(), f.name) == kCommon.end()) own.push_back(&f);
  if (own.empty()) {
    if (common) o << "Fields: the common geometry fields.\n\n";
    return;
  }
  if (s.implemented) {
    o << "| field | arguments | default | a change |\n|---|---|---|---|\n";
    for (const FieldSpec* f : own)
      o << "| `" << f->name << "` | " << arguments(*f) << " | " << default_text(*f) << " | " << role_text(f->role)
        << " |\n";
  } else {
    o << "| field | arguments |\n|---|---|\n";
    for (const FieldSpec* f : own) o << "| `" << f->name << "` | " << arguments(*f) << " |\n";
  }
  o << "\n";
  if (common) o << "Plus the common geometry fields.\n\n";
}

void children_line(std::ostringstream& o, const StatementSpec& s) {
  if (s.children.empty()) return;
  o << "Children: ";
  for (size_t i = 0; i < s.children.size(); ++i) o << (i ? ", " : "") << "`" << s.children[i]->keyword << "`";
  o << "\n\n";
}

void child_sections(std::ostringstream& o, const StatementSpec& s, std::set<const StatementSpec*>& done) {
  for (const StatementSpec* c : s.children) {
    if (c->keyword == "instance" || !done.insert(c).second) continue;
    o << "#### `" << c->keyword << "` (inside `" << s.keyword << "`)\n\n```\n" << form(*c, std::string(c->keyword))
      << "\n```\n\n";
    fields_table(o, *c);
    children_line(o, *c);
    child_sections(o, *c, done);
  }
}

// Kinds declared alike (the primitives) share one section.
bool same_declaration(const StatementSpec& a, const StatementSpec& b) {
  if (a.fields.size() != b.fields.size() || a.implemented != b.implemented || a.children != b.children ||
      a.positional.size() != b.positional.size())
    return false;
  for (size_t i = 0; i < a.fields.size(); ++i)
    if (a.fields[i].name != b.fields[i].name) return false;
  return !a.children.empty() || a.category == Category::Geometry;
}

}  // namespace

std::string statement_reference() {
  std::ostringstream o;
  o << "## 6. Statement reference\n\n"
       "Written from the declarations in `core/slf/schema.cpp` (`slf_reference`; the\n"
       "`language_reference` test keeps this section and the declarations the same). *Common\n"
       "geometry fields* are `texture` (1 to 4 lists `( u v [w] )`), `solid` (default\n"
       "`SLF_SOLID`), `surface` (an id; absent: inherited), `shading` (default `SLF_INHERIT`),\n"
       "`lod` (default `SLF_FULL`), `ribbegin` and `ribend` (strings); all are read where the\n"
       "node is drawn. \"a flag\" takes an `SLF_` word, a number, or a dynamic/macro value; a\n"
       "flag outside the values listed is warned about at the value and reads as the default.\n"
       "\"A change\" says what a new value (a slider, a dynamic value) costs the node: a\n"
       "topology rebuild, a position update, or only a redraw of what it draws beside its\n"
       "result.\n\n";
  const std::vector<const StatementSpec*>& all = all_statements();
  std::set<const StatementSpec*> done;
  for (size_t i = 0; i < all.size(); ++i) {
    const StatementSpec& s = *all[i];
    std::string keywords(s.keyword), heading = "`" + std::string(s.keyword) + "`";
    size_t j = i + 1;
    while (j < all.size() && !all[j]->children.size() && s.children.empty() && same_declaration(s, *all[j]) &&
           s.category == Category::Geometry) {
      keywords += " | " + std::string(all[j]->keyword);
      heading += " `" + std::string(all[j]->keyword) + "`";
      ++j;
    }
    if (s.keyword == "instance") {
      heading += " (inside group-like containers:";
      std::string parents;
      for (const StatementSpec* p : all)
        if (p->child("instance")) parents += (parents.empty() ? " " : ", ") + std::string(p->keyword);
      heading += parents + ")";
    } else if (!s.implemented) {
      heading += " (parsed and kept; built by a later issue)";
    }
    o << "### " << heading << "\n\n```\n"
      << (j > i + 1 ? keywords + "   ID ... end<keyword>" : form(s, keywords)) << "\n```\n\n";
    fields_table(o, s);
    children_line(o, s);
    child_sections(o, s, done);
    i = j - 1;
  }
  std::string out = o.str();
  while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
  return out;
}

}  // namespace slv::slf
