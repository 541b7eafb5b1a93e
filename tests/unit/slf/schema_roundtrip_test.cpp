// Consistency of the statement table with the parser and the `slide create`
// builder: for every statement kind, text (and Tcl words) synthesized from its spec,
// with every field and every child, must parse with no error and keep every field.
#include <gtest/gtest.h>

#include "slf/command.h"
#include "slf/schema.h"
#include "test_util.h"

using namespace slv;
using namespace slv::slf;

namespace {

std::string scalar_text(ValueType t, bool tcl) {
  switch (t) {
    case ValueType::Number: return "1.5";
    case ValueType::Flag: return "SLF_ON";
    case ValueType::Id: return "someId";
    case ValueType::String: return tcl ? "some text" : "\"some text\"";
    case ValueType::Any: return "2";
  }
  return "0";
}

int list_len(const ArgShape& s) { return s.max < 0 ? std::max(s.min, 2) : s.min; }

std::string arg_text(const ArgShape& s) {
  if (!s.list) return scalar_text(s.type, false);
  // (appends, not "a" + b: GCC 12 warns falsely on those, -Wrestrict)
  std::string out = "(";
  for (int i = 0; i < list_len(s); ++i) {
    out += ' ';
    out += scalar_text(s.type, false);
  }
  out += " )";
  return out;
}

std::string arg_word(const ArgShape& s) {
  if (!s.list) return scalar_text(s.type, true);
  std::string out;
  for (int i = 0; i < list_len(s); ++i) {
    if (i) out += ' ';
    out += scalar_text(s.type, true);
  }
  return out;
}

// The full text of a statement with every field (all arguments) and every child.
std::string statement_text(const StatementSpec& s, int depth = 0) {
  std::string out(s.keyword);
  if (s.has_id) {
    out += " id";
    out += std::to_string(depth);
  }
  for (const ArgShape& p : s.positional) {
    out += ' ';
    out += arg_text(p);
  }
  out += '\n';
  for (const FieldSpec& f : s.fields) {
    out += "  ";
    out += f.name;
    for (int i = 0; i < f.max_args; ++i) {
      out += ' ';
      out += arg_text(f.shape(i));
    }
    out += '\n';
  }
  for (const StatementSpec* c : s.children) out += statement_text(*c, depth + 1);
  out += s.end_keyword();
  out += '\n';
  return out;
}

}  // namespace

TEST(SlfSchema, EveryStatementParsesFromItsOwnSpec) {
  int kinds = 0;
  for (const StatementSpec* s : all_statements()) {
    if (!s->top_level) continue;
    SCOPED_TRACE(std::string(s->keyword));
    std::string text = statement_text(*s);
    slftest::Parsed p;
    slftest::parse_text(p, text);
    EXPECT_EQ(p.diags.error_count(), 0u) << text << p.all();
    ASSERT_EQ(p.scene.statements.size(), 1u) << text;
    const Statement& st = p.scene.statements[0];
    EXPECT_EQ(st.keyword, s->keyword);
    EXPECT_EQ(st.positional.size(), s->positional.size());
    ASSERT_EQ(st.fields.size(), s->fields.size()) << text;
    for (size_t i = 0; i < st.fields.size(); ++i) {
      EXPECT_EQ(st.fields[i].name, s->fields[i].name);
      EXPECT_EQ(st.fields[i].args.size(), static_cast<size_t>(s->fields[i].max_args));
    }
    EXPECT_EQ(st.children.size(), s->children.size());
    ++kinds;
  }
  EXPECT_GE(kinds, 36);  // every kind of spec 3 and 11 (instance is not file-level)
}

TEST(SlfSchema, EveryStatementBuildsFromSlideCreateWords) {
  for (const StatementSpec* s : all_statements()) {
    if (!s->top_level) continue;
    SCOPED_TRACE(std::string(s->keyword));
    std::vector<std::string> words;
    if (s->has_id) words.push_back("theId");
    for (const ArgShape& p : s->positional) words.push_back(arg_word(p));
    for (const FieldSpec& f : s->fields) {
      std::string opt = "-";
      opt += f.name;
      words.push_back(opt);
      for (int i = 0; i < f.max_args; ++i) words.push_back(arg_word(f.shape(i)));
    }
    Diagnostics diags;
    std::optional<Statement> st = statement_from_command(s->keyword, words, {}, diags);
    ASSERT_TRUE(st.has_value()) << diags.format_all();
    ASSERT_EQ(st->fields.size(), s->fields.size());
    for (size_t i = 0; i < st->fields.size(); ++i) {
      EXPECT_EQ(st->fields[i].name, s->fields[i].name);
      EXPECT_EQ(st->fields[i].args.size(), static_cast<size_t>(s->fields[i].max_args));
      for (const Arg& a : st->fields[i].args)
        for (const Scalar& e : a.elems) EXPECT_NE(e.kind, Scalar::Kind::Dynamic) << e.text;
    }
  }
}
