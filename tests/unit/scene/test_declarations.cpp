// Walks every declared statement kind and every field (slf/schema.cpp) and checks that
// the one declaration really drives everything made from it: the parser and `slide
// create` accept each field; every dynamic scalar of a node reaches the slot table (it
// is compiled exactly once); every flag field warns the same way, at the value, on a
// value outside its family, written literally or as a dynamic value; every factory
// keyword is declared and every implemented kind has a factory; declared defaults are
// what a node reads when the field is absent.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "fake_engine.h"
#include "scene/field_values.h"
#include "scene/node_factory.h"
#include "scene_fixture.h"
#include "slf/command.h"
#include "slf/schema.h"

using namespace slv;
using namespace slv::slf;

namespace {

// A declared kind with the chain of statements it is written inside (mesh > vertex).
struct Kind {
  const StatementSpec* spec;
  std::vector<const StatementSpec*> parents;  // outermost first
};

std::vector<Kind> all_kinds() {
  std::vector<Kind> out;
  std::set<const StatementSpec*> seen;
  std::function<void(const StatementSpec*, std::vector<const StatementSpec*>)> walk =
      [&](const StatementSpec* s, std::vector<const StatementSpec*> parents) {
        if (!seen.insert(s).second) return;
        out.push_back({s, parents});
        parents.push_back(s);
        for (const StatementSpec* c : s->children) walk(c, parents);
      };
  for (const StatementSpec* s : all_statements())
    walk(s, s->keyword == "instance" ? std::vector<const StatementSpec*>{find_statement("group")}
                                     : std::vector<const StatementSpec*>{});
  return out;
}

// The points, faces and surface the sample statements refer to.
const char* kPrelude =
    "point p0 (0 0 0) endpoint point p1 (1 0 0) endpoint point p2 (0 1 0) endpoint\n"
    "face f0 (p0 p1 p2) endface\n";

std::string scalar_sample(const ArgShape& a, const StatementSpec& owner, const std::string& dynamic) {
  if (a.keyword_ok) return "circle";
  switch (a.type) {
    case ValueType::Id: return owner.keyword == "object" ? "f0" : "p0";
    case ValueType::String: return "\"s\"";
    default: return dynamic.empty() ? "1" : dynamic;
  }
}

// One argument in .slf form; `dynamic` non-empty writes numbers as that script.
// Counts the dynamic scalars written into *n.
std::string arg_sample(const ArgShape& a, const StatementSpec& owner, const std::string& dynamic, int* n) {
  const bool dyn = !dynamic.empty() && a.type != ValueType::Id && a.type != ValueType::String && !a.keyword_ok;
  if (!a.list) {
    if (dyn && n) ++*n;
    return scalar_sample(a, owner, dyn ? dynamic : "");
  }
  int count = a.max < 0 ? std::max(a.min, 3) : a.min;
  if (a.type == ValueType::Id && a.max < 0 && owner.keyword != "object") count = std::max(count, 3);
  std::string s = "(";
  for (int i = 0; i < count; ++i) {
    std::string v = scalar_sample(a, owner, dyn ? dynamic : "");
    if (a.type == ValueType::Id) v = owner.keyword == "object" ? "f0" : "p" + std::to_string(i % 3);
    s += " " + v;
    if (dyn && n) ++*n;
  }
  return s + " )";
}

std::string field_sample(const FieldSpec& f, const StatementSpec& owner, const std::string& dynamic, int* n) {
  std::string s(f.name);
  for (int i = 0; i < f.min_args; ++i) s += " " + arg_sample(f.shape(i), owner, dynamic, n);
  return s;
}

std::string opening(const StatementSpec& s) {
  std::string t(s.keyword);
  if (s.keyword == "instance") return t + " p0";  // the instanced node is the positional
  if (s.has_id) t += " x" + std::string(s.keyword);
  for (const ArgShape& a : s.positional) t += " " + arg_sample(a, s, "", nullptr);
  return t;
}

// The kind written with `body` inside it and inside its parents.
std::string written(const Kind& k, const std::string& body) {
  std::string text = opening(*k.spec) + " " + body + " " + std::string(k.spec->end_keyword());
  for (auto it = k.parents.rbegin(); it != k.parents.rend(); ++it)
    text = opening(**it) + " " + text + " " + std::string((*it)->end_keyword());
  return std::string(kPrelude) + text + "\n";
}

// The statement of kind k in a parsed file (the last top-level one, then down the chain).
const Statement* find_written(const SceneFile& f, const Kind& k) {
  if (f.statements.empty()) return nullptr;
  const Statement* st = &f.statements.back();
  for (size_t i = 1; i <= k.parents.size(); ++i) {
    const StatementSpec* want = i < k.parents.size() ? k.parents[i] : k.spec;
    const Statement* next = nullptr;
    for (const Statement& c : st->children)
      if (c.keyword == want->keyword) next = &c;
    if (!next) return nullptr;
    st = next;
  }
  return st;
}

bool has_node(const Kind& k) {
  const StatementSpec* top = k.parents.empty() ? k.spec : k.parents.front();
  return top->implemented && scene::find_node_factory(top->keyword) != nullptr;
}

}  // namespace

TEST(Declarations, EveryFieldIsAcceptedByTheParser) {
  size_t fields = 0;
  for (const Kind& k : all_kinds())
    for (const FieldSpec& f : k.spec->fields) {
      SCOPED_TRACE(std::string(k.spec->keyword) + " " + std::string(f.name));
      SourceFiles files;
      Diagnostics diags(&files);
      const std::string text = written(k, field_sample(f, *k.spec, "", nullptr));
      SceneFile file = parse_string(text, "walk.slf", files, diags);
      EXPECT_FALSE(diags.has_errors()) << text << diags.format_all();
      const Statement* st = find_written(file, k);
      ASSERT_NE(st, nullptr) << text;
      EXPECT_NE(st->field(f.name), nullptr) << text;
      ++fields;
    }
  EXPECT_GT(fields, 200u);  // the walk reached the whole table
}

TEST(Declarations, EveryFieldIsAnOptionOfSlideCreate) {
  for (const StatementSpec* s : all_statements()) {
    for (const FieldSpec& f : s->fields) {
      if (s->keyword == "instance" && f.name == "id") continue;  // the instance id is its first word
      SCOPED_TRACE(std::string(s->keyword) + " -" + std::string(f.name));
      std::vector<std::string> words;
      if (s->keyword == "instance") words = {"I", "G", "p0"};
      else if (s->has_id) words = {"x"};
      words.push_back("-" + std::string(f.name));
      for (int i = 0; i < f.min_args; ++i) {
        const ArgShape& a = f.shape(i);
        std::string v = arg_sample(a, *s, "", nullptr);
        if (a.list) v = v.substr(1, v.size() - 2);  // Tcl lists have no parentheses
        if (a.type == ValueType::String) v = "s";
        words.push_back(v);
      }
      Diagnostics d;
      std::optional<Statement> st = statement_from_command(s->keyword, words, SourceLoc{-1, 1, 1}, d);
      ASSERT_TRUE(st.has_value()) << d.format_all();
      EXPECT_NE(st->field(f.name), nullptr);
    }
  }
}

TEST(Declarations, EveryDynamicFieldOfANodeReachesASlot) {
  for (const Kind& k : all_kinds()) {
    if (!has_node(k)) continue;
    SCOPED_TRACE(std::string(k.spec->keyword));
    int dynamic = 0;
    std::string body;
    for (const FieldSpec& f : k.spec->fields) body += " " + field_sample(f, *k.spec, "{ v }", &dynamic);
    if (dynamic == 0) continue;  // only ids and strings (facet, edge, render)
    test::SceneFixture fx;
    fx.load(written(k, body));
    test::FakeEngine eng;
    eng.vars["v"] = "1";
    fx.frame(&eng);
    // One compile per dynamic scalar: a field left out of the node's slots would not
    // be compiled, and so would stay at its first value forever.
    EXPECT_EQ(eng.compiles, dynamic) << written(k, body);
  }
}

TEST(Declarations, EveryFlagFieldWarnsTheSameWayOutsideItsFamily) {
  size_t checked = 0;
  for (const Kind& k : all_kinds()) {
    if (!k.spec->implemented) continue;
    for (const FieldSpec& f : k.spec->fields) {
      if (!f.family) continue;
      SCOPED_TRACE(std::string(k.spec->keyword) + " " + std::string(f.name));
      const std::string what = k.spec->keyword == "instance" ? "group xgroup, instance p0"
                               : k.spec->has_id               ? std::string(k.spec->keyword) + " x" + std::string(k.spec->keyword)
                                                              : std::string(k.spec->keyword);
      const std::string expected = ": " + std::string(f.name) + " 99 is not one of " + f.family->describe();
      // Literal: reported when the statement is taken, at the value.
      {
        test::SceneFixture fx;
        const std::string text = written(k, std::string(f.name) + " 99");
        fx.load(text);
        const auto w = fx.located(Severity::Warning, expected);
        ASSERT_EQ(w.size(), 1u) << text << fx.diags.format_all();
        EXPECT_NE(w[0].find(what + expected), std::string::npos) << w[0];
      }
      // Dynamic: reported once when the value changes to it, with the same message.
      if (has_node(k)) {
        test::SceneFixture fx;
        fx.load(written(k, std::string(f.name) + " { v }"));
        test::FakeEngine eng;
        eng.vars["v"] = "1";
        fx.frame(&eng);
        eng.vars["v"] = "99";
        fx.frame(&eng);
        fx.frame(&eng);
        const auto w = fx.located(Severity::Warning, expected);
        ASSERT_EQ(w.size(), 1u) << fx.diags.format_all();
        EXPECT_NE(w[0].find(what + expected), std::string::npos) << w[0];
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 40u);
}

TEST(Declarations, FactoryKeywordsAreDeclaredAndEveryImplementedKindHasOne) {
  for (std::string_view kw : scene::implemented_node_keywords()) {
    const StatementSpec* s = find_statement(kw);
    ASSERT_NE(s, nullptr) << kw;
    EXPECT_TRUE(s->implemented) << kw;
  }
  for (const StatementSpec* s : all_statements()) {
    if (!s->top_level) continue;  // instance: part of a group
    SCOPED_TRACE(std::string(s->keyword));
    scene::NodeFactory make = scene::find_node_factory(s->keyword);
    ASSERT_NE(make, nullptr);
    Statement st;
    st.keyword = std::string(s->keyword);
    st.id = "x";
    Diagnostics d;
    std::unique_ptr<scene::Node> node = make(st, d);
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(node->kind() == scene::NodeKind::Unsupported, !s->implemented);
  }
  EXPECT_EQ(scene::find_node_factory("sweepmorph"), nullptr);  // declared nowhere
  EXPECT_EQ(scene::find_node_factory("bsplinepatch"), nullptr);
}

TEST(Declarations, AbsentFieldsReadAsTheirDeclaredDefaults) {
  for (const Kind& k : all_kinds()) {
    Statement st;
    st.keyword = std::string(k.spec->keyword);
    Diagnostics d;
    scene::FieldValues values(*k.spec, st, st.keyword, d);
    for (const FieldSpec& f : k.spec->fields) {
      if (f.role == Role::Transform) continue;
      SCOPED_TRACE(std::string(k.spec->keyword) + " " + std::string(f.name));
      std::span<const scene::Slot> slots = values.slots(f.name);
      ASSERT_EQ(slots.size(), f.defaults.size());
      for (size_t i = 0; i < slots.size(); ++i) EXPECT_EQ(slots[i].number, f.defaults[i]);
      // A flag's default is one of its family's values.
      if (f.family && !f.defaults.empty()) {
        EXPECT_TRUE(f.family->implements(f.defaults[0]));
      }
      // Every field a node evaluates from has a default (what it reads when absent),
      // but those declared optional (their absence means something).
      const bool evaluated = f.role == Role::Topology || f.role == Role::Geometry || f.role == Role::View;
      const bool valued = f.args.front().type == ValueType::Number || f.args.front().type == ValueType::Flag;
      if (k.spec->implemented && evaluated && valued && !f.optional) {
        EXPECT_FALSE(f.defaults.empty());
      }
    }
  }
}
