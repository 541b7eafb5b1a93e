#include "slf/command.h"

#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "slf/lexer.h"
#include "slf/scalar_token.h"
#include "slf/schema.h"

namespace slv::slf {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

char backslash_char(char c) {
  switch (c) {
    case 'n': return '\n';
    case 't': return '\t';
    case 'r': return '\r';
    default: return c;
  }
}

// A word that stands for itself: an id, a path, an SLF_ flag or $NAME.
bool is_bare_word(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (is_space(c) || c == '{' || c == '}' || c == '[' || c == ']' || c == '(' || c == ')' ||
        c == '"' || c == '\\' || c == ';' || c == '*' || c == '/' || c == '+' || c == '-')
      return false;
  return true;
}

bool is_option_name(std::string_view w) {
  if (w.size() < 2 || w[0] != '-') return false;
  if (!std::isalpha(static_cast<unsigned char>(w[1]))) return false;
  for (char c : w)
    if (is_space(c)) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// "{...}" whose first brace matches the last character: strip that one level.
std::string_view strip_braces(std::string_view s) {
  if (s.size() < 2 || s.front() != '{' || s.back() != '}') return s;
  int depth = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\') {
      ++i;
      continue;
    }
    if (s[i] == '{') ++depth;
    if (s[i] == '}' && --depth == 0) return i + 1 == s.size() ? s.substr(1, s.size() - 2) : s;
  }
  return s;
}

class Builder {
 public:
  Builder(std::string_view keyword, SourceLoc loc, Diagnostics& diags)
      : keyword_(keyword), loc_(loc), diags_(diags) {}

  std::optional<Statement> build(const std::vector<std::string>& words);

 private:
  void error(const std::string& msg) {
    ++errors_;
    std::string who = "slide create " + std::string(keyword_);
    if (!st_.id.empty()) who += " " + st_.id;
    diags_.error(loc_, who + ": " + msg);
  }

  bool number(std::string_view s, double& v) {
    if (!is_number_text(s)) return false;
    std::string tmp(s);
    v = std::strtod(tmp.c_str(), nullptr);
    return !std::isinf(v);
  }

  // One Tcl element as a scalar of the given type.
  bool make_scalar(std::string_view raw, ValueType type, Scalar& out, const std::string& what) {
    out.loc = loc_;
    if (type == ValueType::String) {
      out.kind = Scalar::Kind::String;
      out.text.assign(raw);
      return true;
    }
    std::string_view s = trim(raw);
    double v = 0;
    if (number(s, v)) {
      if (type == ValueType::Id) {
        error(what + ": expected an id but found '" + std::string(s) + "'");
        return false;
      }
      out.kind = Scalar::Kind::Number;
      out.number = v;
      out.text.assign(s);
      return true;
    }
    if (is_number_text(s)) {
      error(what + ": number out of range: '" + std::string(s) + "'");
      return false;
    }
    if (is_bare_word(s)) {
      out.kind = Scalar::Kind::Word;
      out.text.assign(s);
      return true;
    }
    if (s.empty()) {
      if (type == ValueType::Id) {  // SLF_NULL: no id
        out.kind = Scalar::Kind::Word;
        return true;
      }
      error(what + ": expected a value but found an empty string");
      return false;
    }
    out.kind = Scalar::Kind::Dynamic;
    out.text.assign(strip_braces(s));
    return true;
  }

  // One option value (or positional word) as an argument of this shape.
  bool make_arg(const std::string& word, const ArgShape& shape, Arg& out, const std::string& what) {
    out.loc = loc_;
    if (!shape.list) {
      Scalar s;
      if (!make_scalar(word, shape.type, s, what)) return false;
      out.elems.push_back(std::move(s));
      return true;
    }
    std::vector<std::string> elems;
    std::string err;
    if (!split_tcl_list(word, elems, err)) {
      error(what + ": " + err);
      return false;
    }
    if (shape.scalar_ok && elems.size() == 1) {
      Scalar s;
      if (!make_scalar(elems[0], shape.type, s, what)) return false;
      out.elems.push_back(std::move(s));
      return true;
    }
    out.is_list = true;
    for (const std::string& e : elems) {
      Scalar s;
      if (!make_scalar(e, shape.type, s, what)) return false;
      out.elems.push_back(std::move(s));
    }
    if (!shape.count_ok(static_cast<int>(out.elems.size()))) {
      error(what + ": expected " + shape.describe() + " but found a list of " +
            std::to_string(out.elems.size()));
      return false;
    }
    return true;
  }

  void add_field(Field f) {
    f.seq = seq_++;
    st_.fields.push_back(std::move(f));
  }

  bool xforms(const std::string& value);
  // A value lexed from a command's words is located at the command.
  Scalar located(Scalar s) const {
    s.loc = loc_;
    return s;
  }
  bool one_xform(std::string_view text, const std::string& what);

  std::string_view keyword_;
  SourceLoc loc_;
  Diagnostics& diags_;
  const StatementSpec* spec_ = nullptr;
  Statement st_;
  int seq_ = 0;
  int errors_ = 0;
};

// A transform written in SLIDE syntax: `rotate (0 0 1) 30`, `translate (1 0 0)`,
// `lookat eye (..) target (..) up (..)`. Tokens come from the .slf lexer.
bool Builder::one_xform(std::string_view text, const std::string& what) {
  Diagnostics lexdiags;
  Lexer lx(text, -1, lexdiags);
  std::vector<Token> toks;
  for (Token t = lx.next(); t.kind != TokenKind::End && toks.size() < 10000; t = lx.next())
    toks.push_back(std::move(t));
  if (lexdiags.has_errors()) {
    error(what + ": " + lexdiags.all().front().message + " in '" + std::string(text) + "'");
    return false;
  }
  size_t i = 0;
  // Reads the arguments of `spec` from toks[i..]; fills `f`.
  auto read_field = [&](const FieldSpec& spec, Field& f) -> bool {
    for (int a = 0; a < spec.max_args; ++a) {
      const ArgShape& shape = spec.shape(a);
      if (i >= toks.size()) {
        if (a >= spec.min_args) break;
        error(what + ": '" + f.name + "' expects " + shape.describe() + " but the transform ends");
        return false;
      }
      Arg arg;
      arg.loc = loc_;
      if (toks[i].kind == TokenKind::LParen) {
        arg.is_list = true;
        for (++i; i < toks.size() && toks[i].kind != TokenKind::RParen; ++i) {
          const Token& t = toks[i];
          if (!is_scalar_token(t) || t.kind == TokenKind::String) {
            error(what + ": unexpected " + describe(t) + " in '" + std::string(text) + "'");
            return false;
          }
          arg.elems.push_back(located(scalar_of(t)));
        }
        if (i >= toks.size()) {
          error(what + ": missing ')' in '" + std::string(text) + "'");
          return false;
        }
        ++i;  // ')'
        if (!shape.count_ok(static_cast<int>(arg.elems.size()))) {
          error(what + ": '" + f.name + "' expects " + shape.describe() + " but found a list of " +
                std::to_string(arg.elems.size()));
          return false;
        }
      } else if (shape.scalar_ok && toks[i].kind != TokenKind::RParen &&
                 toks[i].kind != TokenKind::String) {
        arg.elems.push_back(located(scalar_of(toks[i])));
        ++i;
      } else if (a >= spec.min_args) {
        break;
      } else {
        error(what + ": '" + f.name + "' expects " + shape.describe() + " but found " +
              describe(toks[i]));
        return false;
      }
      f.args.push_back(std::move(arg));
    }
    return true;
  };

  if (toks.empty() || toks[0].kind != TokenKind::Word) {
    error(what + ": expected a transform (translate, scale, rotate, lookat) but found '" +
          std::string(text) + "'");
    return false;
  }
  std::string name = toks[0].text;
  i = 1;
  if (name == "lookat") {
    const StatementSpec* look = spec_->child("lookat");
    Statement child;
    child.keyword = "lookat";
    child.loc = loc_;
    int cseq = 0;
    while (i < toks.size()) {
      if (toks[i].kind != TokenKind::Word || !look->field(toks[i].text)) {
        error(what + ": lookat takes eye, target and up, not " + describe(toks[i]));
        return false;
      }
      Field f;
      f.name = toks[i].text;
      f.loc = loc_;
      ++i;
      if (!read_field(*look->field(f.name), f)) return false;
      f.seq = cseq++;
      child.fields.push_back(std::move(f));
    }
    child.seq = seq_++;
    st_.children.push_back(std::move(child));
    return true;
  }
  const FieldSpec* fs = (name == "translate" || name == "scale" || name == "rotate")
                            ? spec_->field(name) : nullptr;
  if (!fs) {
    error(what + ": unknown transform '" + name + "' (expected translate, scale, rotate or lookat)");
    return false;
  }
  Field f;
  f.name = name;
  f.loc = loc_;
  if (!read_field(*fs, f)) return false;
  if (i < toks.size()) {
    error(what + ": unexpected " + describe(toks[i]) + " after the " + name + " transform");
    return false;
  }
  add_field(std::move(f));
  return true;
}

bool Builder::xforms(const std::string& value) {
  std::vector<std::string> elems;
  std::string err;
  if (!split_tcl_list(value, elems, err)) {
    error("option '-xforms': " + err);
    return false;
  }
  bool ok = true;
  for (const std::string& e : elems) ok = one_xform(e, "option '-xforms'") && ok;
  return ok;
}

std::optional<Statement> Builder::build(const std::vector<std::string>& words) {
  spec_ = find_statement(keyword_);
  if (!spec_) {
    std::vector<std::string_view> names;
    for (const StatementSpec* s : all_statements()) names.push_back(s->keyword);
    std::string msg = "unknown type '" + std::string(keyword_) + "'";
    std::string_view near = closest_name(keyword_, names);
    if (!near.empty()) msg += "; did you mean '" + std::string(near) + "'?";
    error(msg);
    return std::nullopt;
  }
  st_.keyword.assign(keyword_);
  st_.loc = st_.id_loc = loc_;
  size_t w = 0;
  const bool instance = keyword_ == "instance";

  auto need_word = [&](const char* what) -> const std::string* {
    if (w >= words.size() || is_option_name(words[w])) {
      error(std::string("missing ") + what);
      return nullptr;
    }
    return &words[w++];
  };

  if (spec_->has_id || instance) {
    const std::string* id = need_word("the id");
    if (!id) return std::nullopt;
    if (!is_bare_word(*id)) {
      error("'" + *id + "' is not a valid id");
      return std::nullopt;
    }
    st_.id = *id;
  }
  if (instance) {
    Field idf;
    idf.name = "id";
    idf.loc = loc_;
    idf.args.push_back(Arg{false, {Scalar{Scalar::Kind::Word, 0, st_.id, loc_}}, loc_});
    const std::string* group = need_word("the parent group (slide create instance IID GROUP TARGET)");
    if (!group) return std::nullopt;
    const std::string* target = need_word("the target (slide create instance IID GROUP TARGET)");
    if (!target) return std::nullopt;
    Field parent;
    parent.name = "parent";
    parent.loc = loc_;
    parent.args.push_back(Arg{false, {Scalar{Scalar::Kind::Word, 0, *group, loc_}}, loc_});
    add_field(std::move(idf));
    add_field(std::move(parent));
    st_.positional.push_back(Arg{false, {Scalar{Scalar::Kind::Word, 0, *target, loc_}}, loc_});
  } else {
    for (const ArgShape& shape : spec_->positional) {
      // Positional arguments may be left out in the Tcl form: the seed's defaults
      // write `slide create generalface id -type ...`, and `slide set viewport vp
      // -origin {..}` rebuilds a statement from options only. The scene builder
      // reports a statement that lacks one it needs.
      if (w >= words.size() || is_option_name(words[w])) break;
      Arg a;
      if (!make_arg(words[w++], shape, a, "positional argument")) return std::nullopt;
      st_.positional.push_back(std::move(a));
    }
  }

  while (w < words.size()) {
    const std::string& opt = words[w++];
    if (!is_option_name(opt)) {
      error("expected an option (-name value) but found '" + opt + "'");
      return std::nullopt;
    }
    std::string name = opt.substr(1);
    std::string what = "option '" + opt + "'";
    auto need_value = [&]() -> const std::string* {
      if (w >= words.size()) {
        error(what + " needs a value");
        return nullptr;
      }
      return &words[w++];
    };
    if (instance && name == "xforms") {
      const std::string* v = need_value();
      if (!v || !xforms(*v)) return std::nullopt;
      continue;
    }
    if (name == "contours" && spec_->field("contour")) {
      const std::string* v = need_value();
      if (!v) return std::nullopt;
      std::vector<std::string> lists;
      std::string err;
      if (!split_tcl_list(*v, lists, err)) {
        error(what + ": " + err);
        return std::nullopt;
      }
      for (const std::string& l : lists) {
        Field f;
        f.name = "contour";
        f.loc = loc_;
        Arg a;
        if (!make_arg(l, spec_->field("contour")->shape(0), a, what)) return std::nullopt;
        f.args.push_back(std::move(a));
        add_field(std::move(f));
      }
      continue;
    }
    const FieldSpec* fs = spec_->field(name);
    if (!fs || (instance && name == "id")) {
      std::vector<std::string_view> names;
      for (const FieldSpec& f : spec_->fields) names.push_back(f.name);
      std::string msg = "unknown option '" + opt + "'";
      std::string_view near = closest_name(name, names);
      if (!near.empty()) msg += "; did you mean '-" + std::string(near) + "'?";
      error(msg);
      return std::nullopt;
    }
    Field f;
    f.name = name;
    f.loc = loc_;
    for (int a = 0; a < fs->max_args; ++a) {
      if (a >= fs->min_args && (w >= words.size() || is_option_name(words[w]))) break;
      const std::string* v = need_value();
      if (!v) return std::nullopt;
      Arg arg;
      if (!make_arg(*v, fs->shape(a), arg, what)) return std::nullopt;
      f.args.push_back(std::move(arg));
    }
    add_field(std::move(f));
  }
  if (errors_ > 0) return std::nullopt;
  return std::move(st_);
}

}  // namespace

bool split_tcl_list(std::string_view s, std::vector<std::string>& out, std::string& error) {
  out.clear();
  size_t i = 0, n = s.size();
  while (true) {
    while (i < n && is_space(s[i])) ++i;
    if (i >= n) return true;
    std::string elem;
    if (s[i] == '{') {
      size_t start = ++i;
      int depth = 1;
      while (i < n && depth > 0) {
        if (s[i] == '\\' && i + 1 < n) {
          i += 2;
          continue;
        }
        if (s[i] == '{') ++depth;
        else if (s[i] == '}') --depth;
        ++i;
      }
      if (depth > 0) {
        error = "unmatched open brace in list";
        return false;
      }
      elem.assign(s.substr(start, i - 1 - start));  // braces: contents verbatim
      if (i < n && !is_space(s[i])) {
        error = "list element in braces followed by \"" + std::string(1, s[i]) +
                "\" instead of space";
        return false;
      }
    } else if (s[i] == '"') {
      ++i;
      bool closed = false;
      while (i < n) {
        if (s[i] == '\\' && i + 1 < n) {
          elem += backslash_char(s[i + 1]);
          i += 2;
        } else if (s[i] == '"') {
          ++i;
          closed = true;
          break;
        } else {
          elem += s[i++];
        }
      }
      if (!closed) {
        error = "unmatched open quote in list";
        return false;
      }
      if (i < n && !is_space(s[i])) {
        error = "list element in quotes followed by \"" + std::string(1, s[i]) +
                "\" instead of space";
        return false;
      }
    } else {
      while (i < n && !is_space(s[i])) {
        if (s[i] == '\\' && i + 1 < n) {
          elem += backslash_char(s[i + 1]);
          i += 2;
        } else {
          elem += s[i++];
        }
      }
    }
    out.push_back(std::move(elem));
  }
}

std::optional<Statement> statement_from_command(std::string_view keyword,
                                                const std::vector<std::string>& words,
                                                SourceLoc loc, Diagnostics& diags) {
  return Builder(keyword, loc, diags).build(words);
}

}  // namespace slv::slf
