// Lexer: token kinds, locations, comments, captures, and lexical errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "slf/lexer.h"

using namespace slv;
using namespace slv::slf;

namespace {

struct Lexed {
  std::vector<Token> tokens;  // without the End
  Diagnostics diags;
};

Lexed lex(std::string_view text) {
  Lexed out;
  Lexer lx(text, 0, out.diags);
  for (int guard = 0; guard < 100000; ++guard) {
    Token t = lx.next();
    if (t.kind == TokenKind::End) break;
    out.tokens.push_back(std::move(t));
  }
  return out;
}

std::vector<TokenKind> kinds(const Lexed& l) {
  std::vector<TokenKind> k;
  for (const Token& t : l.tokens) k.push_back(t.kind);
  return k;
}

using K = TokenKind;

}  // namespace

TEST(SlfLexer, WordsNumbersParensWithoutWhitespace) {
  Lexed l = lex("rotate(1 0 0)(90)endinstance");
  ASSERT_EQ(kinds(l), (std::vector<K>{K::Word, K::LParen, K::Number, K::Number, K::Number,
                                      K::RParen, K::LParen, K::Number, K::RParen, K::Word}));
  EXPECT_EQ(l.tokens[0].text, "rotate");
  EXPECT_EQ(l.tokens[7].number, 90.0);
  EXPECT_EQ(l.tokens[9].text, "endinstance");
  EXPECT_EQ(l.tokens[9].loc.col, 18);
  EXPECT_EQ(l.diags.error_count(), 0u);
}

TEST(SlfLexer, NumberGrammar) {
  Lexed l = lex("1 1.0 -1e-1 1.0E5 +2 .5 -.25 7e+2");
  ASSERT_EQ(l.tokens.size(), 8u);
  const double want[] = {1, 1.0, -0.1, 1.0e5, 2, 0.5, -0.25, 700};
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(l.tokens[i].kind, K::Number) << i;
    EXPECT_DOUBLE_EQ(l.tokens[i].number, want[i]) << i;
  }
  EXPECT_EQ(l.diags.error_count(), 0u);
  EXPECT_TRUE(is_number_text("-1e-1"));
  EXPECT_FALSE(is_number_text("1."));
  EXPECT_FALSE(is_number_text("1e"));
  EXPECT_FALSE(is_number_text("-"));
  EXPECT_FALSE(is_number_text("1.2.3"));
}

TEST(SlfLexer, HugeExponentIsDiagnosedNotFatal) {
  Lexed l = lex("1e999999999999 2 -1e400 1e-400");
  ASSERT_EQ(l.tokens.size(), 4u);
  EXPECT_EQ(l.diags.error_count(), 2u);
  EXPECT_NE(l.diags.all()[0].message.find("out of range"), std::string::npos);
  EXPECT_EQ(l.tokens[1].number, 2.0);
  EXPECT_EQ(l.tokens[3].number, 0.0);  // underflow is just zero
}

TEST(SlfLexer, MalformedNumber) {
  Lexed l = lex("1.2.3 4abc");
  EXPECT_EQ(l.diags.error_count(), 2u);
  EXPECT_NE(l.diags.all()[0].message.find("malformed number '1.2.3'"), std::string::npos);
}

TEST(SlfLexer, WordsKeepPathsFlagsAndDollar) {
  Lexed l = lex("gCam.iCam.cam SLF_HOLLOW $SLF_FULL p_0");
  ASSERT_EQ(l.tokens.size(), 4u);
  EXPECT_EQ(l.tokens[0].text, "gCam.iCam.cam");
  EXPECT_EQ(l.tokens[1].text, "SLF_HOLLOW");
  EXPECT_EQ(l.tokens[2].text, "$SLF_FULL");
  for (const Token& t : l.tokens) EXPECT_EQ(t.kind, K::Word);
}

TEST(SlfLexer, StringsWithEscapes) {
  Lexed l = lex(R"(ribbegin "say \"hi\" \\" x)");
  ASSERT_EQ(l.tokens.size(), 3u);
  EXPECT_EQ(l.tokens[1].kind, K::String);
  EXPECT_EQ(l.tokens[1].text, "say \"hi\" \\");
  EXPECT_EQ(l.tokens[2].text, "x");
}

TEST(SlfLexer, UnterminatedStringReportsItsStart) {
  Lexed l = lex("a\n  \"never closed\nmore");
  ASSERT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.diags.all()[0].loc.line, 2);
  EXPECT_EQ(l.diags.all()[0].loc.col, 3);
  EXPECT_NE(l.diags.all()[0].message.find("unterminated string"), std::string::npos);
}

TEST(SlfLexer, LineCommentsEvenAfterTokens) {
  Lexed l = lex("instance tri #note (F C2 -ry 41.8);\nendinstance");
  ASSERT_EQ(l.tokens.size(), 3u);
  EXPECT_EQ(l.tokens[2].text, "endinstance");
  EXPECT_EQ(l.tokens[2].loc.line, 2);
}

TEST(SlfLexer, RegionCommentsNestAndHideEverything) {
  Lexed l = lex("a (* one (* two \" { # *) still comment *) b");
  ASSERT_EQ(l.tokens.size(), 2u);
  EXPECT_EQ(l.tokens[1].text, "b");
  EXPECT_EQ(l.diags.error_count(), 0u);
}

TEST(SlfLexer, UnbalancedRegionCommentIsAnErrorAtTheOpening) {
  Lexed l = lex("a\n (* outer (* inner *)\n b");
  ASSERT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.diags.all()[0].loc.line, 2);
  EXPECT_EQ(l.diags.all()[0].loc.col, 2);
  EXPECT_NE(l.diags.all()[0].message.find("1 level(s) still open"), std::string::npos);
}

TEST(SlfLexer, StrayCommentCloser) {
  Lexed l = lex("a *) b");
  EXPECT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.tokens.size(), 2u);
}

TEST(SlfLexer, DynamicCaptureIsBraceBalancedAndMultiLine) {
  Lexed l = lex("lod {if {$n >= 2} {expr $SLF_FULL} else {\n expr \\} }} next");
  ASSERT_EQ(l.tokens.size(), 3u);
  EXPECT_EQ(l.tokens[1].kind, K::Dynamic);
  EXPECT_EQ(l.tokens[1].text, "if {$n >= 2} {expr $SLF_FULL} else {\n expr \\} }");
  EXPECT_EQ(l.tokens[2].loc.line, 2);
}

TEST(SlfLexer, KeywordGluedToBrace) {
  Lexed l = lex("tclinit{ set a 1 }");
  ASSERT_EQ(kinds(l), (std::vector<K>{K::Word, K::Dynamic}));
  EXPECT_EQ(l.tokens[0].text, "tclinit");
  EXPECT_EQ(l.tokens[1].text, " set a 1 ");
}

TEST(SlfLexer, MacroCapture) {
  Lexed l = lex("( { expr 1.0 } 2.0 %{ expr {3.0} }% )");
  ASSERT_EQ(kinds(l), (std::vector<K>{K::LParen, K::Dynamic, K::Number, K::Macro, K::RParen}));
  EXPECT_EQ(l.tokens[3].text, " expr {3.0} ");
  EXPECT_EQ(l.diags.error_count(), 0u);
}

TEST(SlfLexer, UnterminatedBraceReportsItsStart) {
  Lexed l = lex("x\ny {expr {1}\n\n");
  ASSERT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.diags.all()[0].loc.line, 2);
  EXPECT_EQ(l.diags.all()[0].loc.col, 3);
}

TEST(SlfLexer, MacroWithoutPercentIsAnError) {
  Lexed l = lex("%{ expr 1 } x");
  EXPECT_EQ(l.diags.error_count(), 1u);
  EXPECT_NE(l.diags.all()[0].message.find("'}%'"), std::string::npos);
}

TEST(SlfLexer, CrlfAndBom) {
  Lexed l = lex("\xEF\xBB\xBFpoint p\r\n( 1 2 3 )\r\nendpoint\r\n");
  ASSERT_EQ(l.tokens.size(), 8u);
  EXPECT_EQ(l.tokens[0].text, "point");
  EXPECT_EQ(l.tokens[0].loc.col, 1);
  EXPECT_EQ(l.tokens[1].text, "p");  // no '\r' glued to it
  EXPECT_EQ(l.tokens[7].text, "endpoint");
  EXPECT_EQ(l.tokens[7].loc.line, 3);
  EXPECT_EQ(l.tokens[7].loc.col, 1);
  EXPECT_EQ(l.diags.error_count(), 0u);
}

TEST(SlfLexer, BinaryBytesAreReportedABoundedNumberOfTimes) {
  std::string bin(5000, '\0');
  bin += "word";
  Lexed l = lex(bin);
  EXPECT_EQ(l.diags.error_count(), static_cast<size_t>(Lexer::kMaxBinaryReports + 1));
  ASSERT_EQ(l.tokens.size(), 1u);
  EXPECT_EQ(l.tokens[0].text, "word");
}

TEST(SlfLexer, StrayClosingBrace) {
  Lexed l = lex("a } b");
  EXPECT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.tokens.size(), 2u);
}
