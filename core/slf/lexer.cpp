#include "slf/lexer.h"

#include "slf/line_ends.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace slv::slf {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A word ends at whitespace, a parenthesis, a brace, a quote or a line comment.
// (`tclinit{`, `rotate(1 0 0)(90)` and `)endface` all occur in real files.)
bool ends_word(char c) {
  return is_space(c) || c == '(' || c == ')' || c == '{' || c == '}' || c == '"' ||
         c == '#';
}

// Text that starts like a number (so it cannot be an id): a digit, or a sign or
// point followed by a digit or point.
bool looks_numeric(std::string_view s) {
  if (s.empty()) return false;
  size_t i = 0;
  if (s[0] == '-' || s[0] == '+') i = 1;
  if (i < s.size() && s[i] == '.') ++i;
  return i < s.size() && is_digit(s[i]);
}

std::string quoted(std::string_view s) {
  constexpr size_t kMax = 40;  // messages about garbage stay short
  std::string out = "'";
  if (s.size() > kMax) {
    out.append(s.substr(0, kMax));
    out += "...";
  } else {
    out.append(s);
  }
  out += "'";
  return out;
}

}  // namespace

bool is_number_text(std::string_view s) {
  // [-+]?([0-9]*[.])?[0-9]+([eE][-+]?[0-9]+)?   (spec 2.3, plus a harmless '+')
  size_t i = 0, n = s.size();
  if (i < n && (s[i] == '-' || s[i] == '+')) ++i;
  size_t int_digits = 0;
  while (i < n && is_digit(s[i])) ++i, ++int_digits;
  size_t frac_digits = 0;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && is_digit(s[i])) ++i, ++frac_digits;
    if (frac_digits == 0) return false;  // "1." is not in the grammar
  } else if (int_digits == 0) {
    return false;
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '-' || s[i] == '+')) ++i;
    size_t exp_digits = 0;
    while (i < n && is_digit(s[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::End: return "end of file";
    case TokenKind::LParen: return "'('";
    case TokenKind::RParen: return "')'";
    case TokenKind::Dynamic: return "a '{...}' dynamic value";
    case TokenKind::Macro: return "a '%{...}%' macro";
    case TokenKind::String: return "string " + quoted(t.text);
    case TokenKind::Number:
    case TokenKind::Word: return quoted(t.text);
  }
  return "?";
}

Lexer::Lexer(std::string_view text, int file, Diagnostics& diags)
    : text_(text), file_(file), diags_(diags) {
  // A UTF-8 byte-order mark is not content.
  if (text_.size() >= 3 && text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
}

bool Lexer::is_invalid_byte(unsigned char c) const {
  return (c < 0x20 && !is_space(static_cast<char>(c))) || c == 0x7f;
}

void Lexer::report_invalid_byte() {
  if (binary_reports_ < kMaxBinaryReports) {
    char hex[8];
    static const char* digits = "0123456789abcdef";
    unsigned char c = static_cast<unsigned char>(text_[pos_]);
    hex[0] = '0'; hex[1] = 'x'; hex[2] = digits[c >> 4]; hex[3] = digits[c & 15];
    hex[4] = '\0';
    diags_.error(here(), std::string("invalid byte ") + hex + " (binary data is not SLIDE text)");
  } else if (binary_reports_ == kMaxBinaryReports) {
    diags_.error(here(), "further invalid bytes in this file are not reported");
  }
  ++binary_reports_;
}

void Lexer::advance() {
  if (at_end()) return;
  if (is_invalid_byte(static_cast<unsigned char>(text_[pos_]))) report_invalid_byte();
  // A CR that begins CR LF or CR CR LF is not a line end of its own: the LF ends the
  // line (slf/line_ends.h).
  const char c = text_[pos_];
  if (c == '\n' || (c == '\r' && line_end_length(text_, pos_) == 1)) {
    ++line_;
    col_ = 1;
  } else {
    ++col_;
  }
  ++pos_;
}

bool Lexer::continues_line() const {
  return peek() == '\\' && line_end_length(text_, pos_ + 1) > 0;
}

void Lexer::skip_region_comment() {
  // Only "(*" and "*)" mean anything inside; everything else (quotes, braces, '#')
  // is comment text. Keep the open positions to report an unbalanced nest.
  // Only the outermost opening and a depth are kept: a file of a million "(*" must
  // not cost a million locations.
  SourceLoc outer = here();
  size_t depth = 1;
  advance();
  advance();
  while (!at_end()) {
    if (peek() == '(' && peek(1) == '*') {
      ++depth;
      advance();
      advance();
    } else if (peek() == '*' && peek(1) == ')') {
      advance();
      advance();
      if (--depth == 0) return;
    } else {
      advance();
    }
  }
  diags_.error(outer, "unterminated region comment '(*': " + std::to_string(depth) +
                          " level(s) still open at end of file");
}

void Lexer::skip_space_and_comments() {
  while (!at_end()) {
    char c = peek();
    if (is_space(c) || is_invalid_byte(static_cast<unsigned char>(c))) {
      advance();
    } else if (continues_line()) {
      advance();  // the backslash; the line end is whitespace
    } else if (c == '#') {
      // To the line end of any kind (a CR-only file is not one long comment). A
      // backslash does not continue a comment (spec 2.2: "to the end of the line"),
      // so a stray one cannot hide the next statement.
      while (!at_end() && peek() != '\n' && peek() != '\r') advance();
    } else if (c == '(' && peek(1) == '*') {
      skip_region_comment();
    } else if (c == '*' && peek(1) == ')') {
      diags_.error(here(), "'*)' without a matching '(*'");
      advance();
      advance();
    } else {
      return;
    }
  }
}

Token Lexer::next() {
  skip_space_and_comments();
  Token t;
  t.loc = here();
  if (at_end()) return t;  // End
  char c = peek();
  if (c == '(') {
    advance();
    t.kind = TokenKind::LParen;
    return t;
  }
  if (c == ')') {
    advance();
    t.kind = TokenKind::RParen;
    return t;
  }
  if (c == '"') return lex_string();
  if (c == '{') return lex_braces(false);
  if (c == '%' && peek(1) == '{') return lex_braces(true);
  if (c == '}') {
    diags_.error(t.loc, "'}' without a matching '{'");
    advance();
    return next();
  }
  return lex_word();
}

Token Lexer::lex_string() {
  Token t;
  t.kind = TokenKind::String;
  t.loc = here();
  advance();  // opening quote
  while (!at_end()) {
    char c = peek();
    if (c == '"') {
      advance();
      return t;
    }
    // \" is a quote and \\ a backslash (so a string can end in one); any other
    // backslash is kept as written, since RIB text is passed through.
    if (c == '\\' && (peek(1) == '"' || peek(1) == '\\')) {
      advance();
      c = peek();
    }
    t.text += c;
    advance();
  }
  diags_.error(t.loc, "unterminated string: no closing '\"' before end of file");
  return t;
}

Token Lexer::lex_braces(bool macro) {
  Token t;
  t.kind = macro ? TokenKind::Macro : TokenKind::Dynamic;
  t.loc = here();
  if (macro) advance();  // '%'
  advance();             // '{'
  size_t start = pos_;
  int depth = 1;
  // Tcl's rule: braces nest; a backslash makes the next character ordinary.
  while (!at_end()) {
    char c = peek();
    if (c == '\\') {
      advance();
      advance();
      continue;
    }
    if (c == '{') {
      ++depth;
    } else if (c == '}') {
      if (--depth == 0) {
        t.text.assign(text_.substr(start, pos_ - start));
        advance();  // '}'
        if (macro) {
          if (peek() == '%')
            advance();
          else
            diags_.error(t.loc, "macro '%{' is not closed by '}%' (the matching '}' "
                                "is not followed by '%')");
        }
        return t;
      }
    }
    advance();
  }
  t.text.assign(text_.substr(start));
  diags_.error(t.loc, std::string("unterminated ") +
                          (macro ? "macro '%{': no matching '}%'"
                                 : "'{': no matching '}'") +
                          " before end of file");
  return t;
}

Token Lexer::lex_word() {
  Token t;
  t.loc = here();
  size_t start = pos_;
  while (!at_end()) {
    char c = peek();
    if (ends_word(c) || is_invalid_byte(static_cast<unsigned char>(c)) || continues_line()) break;
    if (c == '%' && peek(1) == '{' && pos_ > start) break;
    advance();
  }
  std::string_view s = text_.substr(start, pos_ - start);
  if (s.empty()) {  // cannot happen (next() dispatched every delimiter), but never loop
    advance();
    return next();
  }
  if (is_number_text(s)) {
    t.kind = TokenKind::Number;
    t.text.assign(s);
    errno = 0;
    char* endp = nullptr;
    double v = std::strtod(t.text.c_str(), &endp);
    if (std::isinf(v) || (errno == ERANGE && std::fabs(v) > 1.0)) {
      diags_.error(t.loc, "number out of range: " + quoted(s));
      v = 0.0;
    }
    t.number = v;  // underflow to (sub)normal or zero is fine
    return t;
  }
  if (looks_numeric(s)) {
    diags_.error(t.loc, "malformed number " + quoted(s));
    t.kind = TokenKind::Number;
    t.text.assign(s);
    return t;
  }
  t.kind = TokenKind::Word;
  t.text.assign(s);
  return t;
}

}  // namespace slv::slf
