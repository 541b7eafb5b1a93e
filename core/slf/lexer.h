// Lexer for SLIDE (.slf) text: turns bytes into tokens with file:line:col locations.
//
// The token set follows spec/slide-language.md section 2: bare words (ids, keywords,
// paths a.b.c, SLF_ flags, $SLF_NAME), numbers, "strings", parentheses, `{ ... }`
// dynamic values (captured raw, brace-balanced), `%{ ... }%` macros, and End.
// Comments (`# ...` to end of line, nesting `(* ... *)`) are skipped here. Lexical
// errors go to Diagnostics and lexing continues, so one bad byte never hides the
// rest of the file.
#pragma once

#include <string>
#include <string_view>

#include "util/diagnostics.h"

namespace slv::slf {

enum class TokenKind { Word, Number, String, LParen, RParen, Dynamic, Macro, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;     // word text; string/dynamic/macro contents (unescaped, no delimiters)
  double number = 0.0;  // for Number
  SourceLoc loc;
};

// A short human-readable rendering of a token for messages: 'endface', '(' , "end of file".
std::string describe(const Token& t);

class Lexer {
 public:
  // `text` must outlive the lexer. `file` is the SourceFiles index used in locations.
  Lexer(std::string_view text, int file, Diagnostics& diags);

  // The next token; End forever once the input is exhausted.
  Token next();

  // Invalid (control/binary) bytes are reported at most this many times per file.
  static constexpr int kMaxBinaryReports = 5;

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  char peek(size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  void advance();  // one byte, keeping line/col
  // A backslash right before a line end (of any kind): as in Tcl, the pair is
  // whitespace, so a statement may be continued on the next line.
  bool continues_line() const;
  SourceLoc here() const { return {file_, line_, col_}; }

  void skip_space_and_comments();
  void skip_region_comment();
  bool is_invalid_byte(unsigned char c) const;
  void report_invalid_byte();

  Token lex_string();
  Token lex_braces(bool macro);
  Token lex_word();

  std::string_view text_;
  int file_;
  Diagnostics& diags_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  int binary_reports_ = 0;
};

// True when `s` is a complete number in the grammar of spec 2.3 (with an optional
// leading '+' as well as '-').
bool is_number_text(std::string_view s);

}  // namespace slv::slf
