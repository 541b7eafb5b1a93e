// Line ends of every kind (LF, CR LF, CR alone, CR CR LF), a backslash before any of
// them continuing a line, and the exact line:col of what follows each kind: in the
// lexer, in parser diagnostics, and in the Tcl text of blocks (slf/line_ends.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "slf/lexer.h"
#include "slf/line_ends.h"
#include "test_util.h"

using namespace slv;
using namespace slv::slf;
using slftest::Parsed;

namespace {

struct Ending {
  const char* name;
  const char* text;
};
const Ending kEndings[] = {{"LF", "\n"}, {"CRLF", "\r\n"}, {"CR", "\r"}, {"CRCRLF", "\r\r\n"}};

// `lines` joined with `eol` after each but the last.
std::string join(const std::vector<std::string>& lines, const std::string& eol) {
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) out += lines[i] + (i + 1 < lines.size() ? eol : "");
  return out;
}

std::vector<Token> lex_all(std::string_view text, Diagnostics& diags) {
  std::vector<Token> out;
  Lexer lx(text, 0, diags);
  for (Token t = lx.next(); t.kind != TokenKind::End; t = lx.next()) out.push_back(t);
  return out;
}

}  // namespace

TEST(SlfLineEnds, LengthOfEachKind) {
  EXPECT_EQ(line_end_length("a\nb", 1), 1u);
  EXPECT_EQ(line_end_length("a\r\nb", 1), 2u);
  EXPECT_EQ(line_end_length("a\rb", 1), 1u);
  EXPECT_EQ(line_end_length("a\r\r\nb", 1), 3u);
  EXPECT_EQ(line_end_length("a\r\r\nb", 2), 2u);  // the second CR begins a CR LF
  EXPECT_EQ(line_end_length("a\r\r\r\n", 1), 1u);  // a lone CR, then CR CR LF
  EXPECT_EQ(line_end_length("a\r", 1), 1u);
  EXPECT_EQ(line_end_length("ab", 1), 0u);
  EXPECT_EQ(line_end_length("ab", 5), 0u);
}

TEST(SlfLineEnds, NormalizedTextHasOneLfPerLineEnd) {
  EXPECT_EQ(normalize_line_ends("a\nb\r\nc\rd\r\r\ne"), "a\nb\nc\nd\ne");
  EXPECT_EQ(normalize_line_ends("x\r\r\r\ny\r\r"), "x\n\ny\n\n");
  EXPECT_EQ(normalize_line_ends("set a 1 \\\r\r\n  + 2"), "set a 1 \\\n  + 2");
  EXPECT_EQ(normalize_line_ends("no line end"), "no line end");
}

TEST(SlfLineEnds, LinesAndColumnsAfterEachKind) {
  for (const Ending& e : kEndings) {
    SCOPED_TRACE(e.name);
    Diagnostics diags;
    // A comment must end at the line end (a CR-only file is not one long comment).
    std::vector<Token> t = lex_all(join({"# comment", "point p", "  1.2.3", "x"}, e.text), diags);
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[0].text, "point");
    EXPECT_EQ(t[0].loc.line, 2);
    EXPECT_EQ(t[0].loc.col, 1);
    EXPECT_EQ(t[1].text, "p");  // no CR glued to the word
    EXPECT_EQ(t[1].loc.col, 7);
    EXPECT_EQ(t[3].text, "x");
    EXPECT_EQ(t[3].loc.line, 4);
    EXPECT_EQ(t[3].loc.col, 1);
    ASSERT_EQ(diags.all().size(), 1u);
    EXPECT_EQ(diags.all()[0].loc.line, 3);
    EXPECT_EQ(diags.all()[0].loc.col, 3);
    EXPECT_NE(diags.all()[0].message.find("malformed number"), std::string::npos);
  }
}

TEST(SlfLineEnds, AllKindsMixedInOneFile) {
  Diagnostics diags;
  std::vector<Token> t = lex_all("a\nb\r\nc\rd\r\r\ne\r\r\r\nf", diags);
  ASSERT_EQ(t.size(), 6u);
  const int want_line[] = {1, 2, 3, 4, 5, 7};  // CR CR CR LF: a lone CR, then CR CR LF
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].loc.line, want_line[i]) << t[i].text;
    EXPECT_EQ(t[i].loc.col, 1) << t[i].text;
  }
  EXPECT_EQ(diags.error_count(), 0u);
}

TEST(SlfLineEnds, BackslashBeforeEachKindContinuesTheLine) {
  for (const Ending& e : kEndings) {
    SCOPED_TRACE(e.name);
    Diagnostics diags;
    std::vector<Token> t = lex_all(join({"point p ( 1 2 \\", "   3 ) end\\", "point", "  1.2.3"}, e.text), diags);
    std::vector<std::string> texts;
    for (const Token& k : t) texts.push_back(k.kind == TokenKind::LParen ? "(" : k.kind == TokenKind::RParen ? ")" : k.text);
    // No backslash token; a continuation separates words, as in Tcl.
    EXPECT_EQ(texts, (std::vector<std::string>{"point", "p", "(", "1", "2", "3", ")", "end", "point", "1.2.3"}));
    ASSERT_GE(t.size(), 9u);
    EXPECT_EQ(t[5].loc.line, 2);
    EXPECT_EQ(t[5].loc.col, 4);
    EXPECT_EQ(t[8].loc.line, 3);
    EXPECT_EQ(t[8].loc.col, 1);
    ASSERT_EQ(diags.all().size(), 1u);
    EXPECT_EQ(diags.all()[0].loc.line, 4);
    EXPECT_EQ(diags.all()[0].loc.col, 3);
  }
}

TEST(SlfLineEnds, BackslashDoesNotContinueAComment) {
  for (const Ending& e : kEndings) {
    SCOPED_TRACE(e.name);
    Diagnostics diags;
    std::vector<Token> t = lex_all(join({"# a note \\", "x"}, e.text), diags);
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].text, "x");
    EXPECT_EQ(t[0].loc.line, 2);
  }
}

TEST(SlfLineEnds, DynamicValuesAndStringsCountTheirLines) {
  for (const Ending& e : kEndings) {
    SCOPED_TRACE(e.name);
    Diagnostics diags;
    std::vector<Token> t =
        lex_all(join({"{ expr 1 \\", "  + 2 }", "\"two", "lines\"", "  1.2.3"}, e.text), diags);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].kind, TokenKind::Dynamic);
    EXPECT_EQ(normalize_line_ends(t[0].text), " expr 1 \\\n  + 2 ");
    EXPECT_EQ(t[1].kind, TokenKind::String);
    EXPECT_EQ(t[1].loc.line, 3);
    EXPECT_EQ(t[2].loc.line, 5);
    EXPECT_EQ(t[2].loc.col, 3);
  }
}

TEST(SlfLineEnds, ParserDiagnosticsAfterEachKind) {
  for (const Ending& e : kEndings) {
    SCOPED_TRACE(e.name);
    Parsed p;
    slftest::parse_text(p, join({"surface sRed \\", "  color (1 0 0) endsurface", "tclinit {", "  set a 1",
                                 "}", "  frobnicate sRed"},
                                e.text));
    ASSERT_EQ(p.scene.statements.size(), 1u) << p.all();
    EXPECT_EQ(p.scene.statements[0].id, "sRed");
    ASSERT_EQ(p.scene.tcl_blocks.size(), 1u);
    EXPECT_EQ(p.scene.tcl_blocks[0].loc.line, 3);
    EXPECT_EQ(normalize_line_ends(p.scene.tcl_blocks[0].script), "\n  set a 1\n");
    EXPECT_EQ(p.diags.error_count(), 1u) << p.all();
    EXPECT_NE(p.all().find("test.slf:6:3: error"), std::string::npos) << p.all();
  }
}
