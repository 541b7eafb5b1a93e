// A token as the value it stands for: the one conversion both front ends use, the .slf
// parser on the file's tokens and `slide create -xforms` on the lexed text of a
// transform (command.cpp), so a value means the same written either way.
#pragma once

#include <utility>

#include "slf/ast.h"
#include "slf/lexer.h"

namespace slv::slf {

// Numbers, words, strings, dynamic values and macros are one scalar each.
inline bool is_scalar_token(const Token& t) {
  return t.kind == TokenKind::Number || t.kind == TokenKind::Word || t.kind == TokenKind::String ||
         t.kind == TokenKind::Dynamic || t.kind == TokenKind::Macro;
}

// The scalar of a scalar token, located at the token.
inline Scalar scalar_of(Token t) {
  Scalar s;
  s.loc = t.loc;
  switch (t.kind) {
    case TokenKind::Number: s.kind = Scalar::Kind::Number; s.number = t.number; break;
    case TokenKind::String: s.kind = Scalar::Kind::String; break;
    case TokenKind::Dynamic: s.kind = Scalar::Kind::Dynamic; break;
    case TokenKind::Macro: s.kind = Scalar::Kind::Macro; break;
    default: s.kind = Scalar::Kind::Word; break;
  }
  s.text = std::move(t.text);
  return s;
}

}  // namespace slv::slf
