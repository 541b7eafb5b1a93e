// Recursive-descent parser over the statement table. Recovery strategy (so every
// error in a file is reported, not just the first):
//  - inside a statement, an unknown word is an unknown field: report it, skip its
//    arguments up to the next word that means something here (a field, a child, an
//    end keyword, or a file-level keyword);
//  - the end keyword of an enclosing statement, or a file-level keyword, closes the
//    statements that are still open (one "expected 'endX'" error);
//  - at file level, an unknown word is an unknown statement: skip to its own
//    end keyword, or to the next file-level keyword.
#include "slf/parser.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "slf/lexer.h"
#include "slf/scalar_token.h"
#include "slf/schema.h"
#include "util/confine.h"

namespace slv::slf {

namespace {

namespace fs = std::filesystem;

std::string q(std::string_view s) {
  std::string out;  // (not "'" + s + "'": GCC 12 warns falsely about that, -Wrestrict)
  out.reserve(s.size() + 2);
  out.push_back('\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

// How a statement body ended.
enum class Close {
  Ok,     // its end keyword was read, or an enclosing end keyword closes it
  Abort,  // a file-level keyword or end of file: every open statement is closed
};

// Any statement spec with this keyword, including child specs ("vertex" in mesh).
const StatementSpec* find_any_spec(std::string_view kw) {
  if (const StatementSpec* s = find_statement(kw)) return s;
  for (const StatementSpec* top : all_statements()) {
    std::vector<const StatementSpec*> todo{top};
    for (size_t i = 0; i < todo.size() && i < 64; ++i) {
      for (const StatementSpec* c : todo[i]->children) {
        if (c->keyword == kw) return c;
        todo.push_back(c);
      }
    }
  }
  return nullptr;
}

// Where a child statement may appear, for "only allowed inside" messages.
std::string parents_of(std::string_view kw) {
  std::string out;
  for (const StatementSpec* top : all_statements()) {
    if (top->child(kw)) out += (out.empty() ? "" : ", ") + std::string(top->keyword);
    for (const StatementSpec* c : top->children)
      if (c->child(kw) && out.find(std::string(c->keyword)) == std::string::npos)
        out += (out.empty() ? "" : ", ") + std::string(c->keyword);
  }
  return out;
}

bool ends_some_statement(std::string_view w) {
  if (w.size() <= 3 || w.substr(0, 3) != "end") return false;
  const StatementSpec* s = find_any_spec(w.substr(3));
  return s != nullptr || w == "endpoint";
}

// Only regular files are read (a device such as /dev/zero, a FIFO or a directory
// would never end or make no sense), and at most max_bytes of them: `why` says which
// rule a refused file broke ("" when it could not be opened at all).
std::string read_file(const std::string& path, size_t max_bytes, bool& ok, bool& too_big, std::string* why) {
  ok = too_big = false;
  why->clear();
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st)) {
    *why = fs::is_directory(st) ? "is a directory" : "is not a regular file (a device, FIFO or socket)";
    return {};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  auto size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    too_big = true;
    return {};
  }
  // Read no more than the limit even if the file grows meanwhile.
  std::string text(std::min<uintmax_t>(ec ? max_bytes + 1 : size + 1, max_bytes + 1), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > max_bytes) {
    too_big = true;
    return {};
  }
  ok = true;
  return text;
}

class Parser {
 public:
  Parser(SourceFiles& files, Diagnostics& diags, const ParseLimits& limits)
      : files_(files), diags_(diags), limits_(limits) {}

  SceneFile run(std::string_view text, int file) {
    parse_text(text, file);
    return std::move(out_);
  }

  // Includes in progress, for cycle detection: canonical path and file index.
  std::vector<std::pair<std::string, int>> include_stack;

 private:
  // ---- one file's token stream ----
  struct Stream {
    Lexer lex;
    Token ahead;
    bool has = false;
    Stream(std::string_view text, int file, Diagnostics& d) : lex(text, file, d) {}
    const Token& peek() {
      if (!has) ahead = lex.next(), has = true;
      return ahead;
    }
    Token take() {
      peek();
      has = false;
      return std::move(ahead);
    }
  };

  // One open statement, for end-keyword matching and messages.
  struct Frame {
    const StatementSpec* spec;
    const Statement* st;
  };

  static bool is_scalar(const Token& t) { return is_scalar_token(t); }

  static std::string name_of(const Frame& f) {
    std::string s(f.spec->keyword);
    if (!f.st->id.empty()) s += " " + q(f.st->id);
    return s;
  }

  // A word that closes or starts something at an outer level: an end keyword of an
  // open statement, or a file-level keyword.
  bool is_outer_stop(std::string_view w) const {
    if (is_resync_keyword(w)) return true;
    for (const Frame& f : chain_)
      if (f.spec->is_end(w)) return true;
    return false;
  }
  // A word with a meaning in the innermost open statement (or outer levels).
  bool is_stop(std::string_view w) const {
    if (is_outer_stop(w)) return true;
    if (chain_.empty()) return find_statement(w) != nullptr;
    const StatementSpec* s = chain_.back().spec;
    return s->field(w) || s->child(w);
  }

  static Scalar to_scalar(Token&& t) { return scalar_of(std::move(t)); }

  // A literal of the wrong kind for its slot (dynamic values and macros fit anywhere).
  bool type_ok(ValueType type, const Token& t, const std::string& what, const std::string& shape) {
    bool bad = (type == ValueType::Number && t.kind == TokenKind::String) ||
               (type == ValueType::Id &&
                (t.kind == TokenKind::Number || t.kind == TokenKind::String));
    if (bad) diags_.error(t.loc, what + ": expected " + shape + " but found " + describe(t));
    return !bad;
  }

  // A parenthesized list; the '(' is next.
  bool parse_list(Stream& ts, const ArgShape& shape, Arg& out, const std::string& what) {
    Token open = ts.take();
    out.is_list = true;
    out.loc = open.loc;
    bool ok = true;
    std::string elem_shape = shape.type == ValueType::Id ? "an id" :
                             shape.type == ValueType::Number ? "a number" : "a value";
    for (size_t guard = 0;; ++guard) {
      const Token& t = ts.peek();
      if (t.kind == TokenKind::RParen) {
        ts.take();
        break;
      }
      if (t.kind == TokenKind::End) {
        diags_.error(open.loc, what + ": unterminated '(': no matching ')' before end of file");
        return false;
      }
      if (t.kind == TokenKind::LParen) {
        diags_.error(t.loc, what + ": expected " + shape.describe() +
                                " but found a nested '(' (lists do not nest)");
        ts.take();
        ok = false;
        continue;
      }
      if (t.kind == TokenKind::Word && is_outer_stop(t.text)) {
        diags_.error(t.loc, what + ": expected ')' to close the '(' at " +
                                diags_.format_location(open.loc) + " but found " + describe(t));
        return false;
      }
      if (!type_ok(shape.type, t, what, elem_shape)) {
        ts.take();
        ok = false;
        continue;
      }
      out.elems.push_back(to_scalar(ts.take()));
      (void)guard;
    }
    if (ok && !shape.count_ok(static_cast<int>(out.elems.size()))) {
      diags_.error(open.loc, what + ": expected " + shape.describe() + " but found a list of " +
                                 std::to_string(out.elems.size()));
      return false;
    }
    return ok;
  }

  // True when `t` can begin an argument of this shape (used for optional arguments).
  bool can_start(const ArgShape& shape, const Token& t) const {
    if (t.kind == TokenKind::LParen) return shape.list;
    if (!is_scalar(t)) return false;
    if (shape.list && !shape.scalar_ok) return false;
    return shape.keyword_ok || !(t.kind == TokenKind::Word && is_stop(t.text));
  }

  bool parse_arg(Stream& ts, const ArgShape& shape, Arg& out, const std::string& what) {
    const Token& t = ts.peek();
    out.loc = t.loc;
    if (t.kind == TokenKind::LParen) {
      if (shape.list) return parse_list(ts, shape, out, what);
    } else if (is_scalar(t) &&
               (shape.keyword_ok || !(t.kind == TokenKind::Word && is_outer_stop(t.text))) &&
               (!shape.list || shape.scalar_ok)) {
      if (!type_ok(shape.type, t, what, shape.describe())) {
        ts.take();
        return false;
      }
      out.is_list = false;
      out.elems.push_back(to_scalar(ts.take()));
      return true;
    }
    diags_.error(t.loc, what + ": expected " + shape.describe() + " but found " + describe(t));
    return false;
  }

  // Skips what follows an unknown field or a misplaced token, up to a word that
  // means something here.
  void skip_args(Stream& ts) {
    for (;;) {
      const Token& t = ts.peek();
      if (t.kind == TokenKind::End) return;
      if (t.kind == TokenKind::Word && is_stop(t.text)) return;
      ts.take();
    }
  }

  void parse_field(Stream& ts, const FieldSpec& spec, Token name, Statement& st, int& seq) {
    Field f;
    f.name = std::move(name.text);
    f.loc = name.loc;
    std::string what = name_of(chain_.back()) + " field " + q(f.name);
    bool ok = true;
    for (int i = 0; i < spec.max_args; ++i) {
      const ArgShape& shape = spec.shape(i);
      if (i >= spec.min_args && !can_start(shape, ts.peek())) break;
      Arg a;
      if (!parse_arg(ts, shape, a, what)) {
        ok = false;
        break;
      }
      f.args.push_back(std::move(a));
    }
    if (!ok) return;  // reported; the field is dropped
    f.seq = seq++;
    st.fields.push_back(std::move(f));
  }

  // The body of a statement whose keyword was just read.
  Close parse_statement(Stream& ts, const StatementSpec& spec, Token kw, Statement& st) {
    st.keyword = std::move(kw.text);
    st.loc = kw.loc;
    chain_.push_back({&spec, &st});
    Close c = parse_body(ts, spec, st);
    chain_.pop_back();
    return c;
  }

  Close parse_body(Stream& ts, const StatementSpec& spec, Statement& st) {
    if (spec.has_id) {
      const Token& t = ts.peek();
      if (t.kind == TokenKind::Word && !is_stop(t.text)) {
        st.id_loc = t.loc;
        st.id = ts.take().text;
      } else {
        diags_.error(t.loc, std::string(spec.keyword) + ": expected an id but found " +
                                describe(t));
      }
    }
    for (size_t i = 0; i < spec.positional.size(); ++i) {
      Arg a;
      if (parse_arg(ts, spec.positional[i], a, name_of(chain_.back())))
        st.positional.push_back(std::move(a));
    }
    int seq = 0;
    for (;;) {
      const Token& t = ts.peek();
      if (t.kind == TokenKind::End) {
        diags_.error(st.loc, name_of(chain_.back()) + " is not closed: expected " +
                                 q(spec.end_keyword()) + " before end of file");
        return Close::Abort;
      }
      if (t.kind != TokenKind::Word) {
        diags_.error(t.loc, name_of(chain_.back()) + ": expected a field name or " +
                                q(spec.end_keyword()) + " but found " + describe(t));
        ts.take();
        skip_args(ts);
        continue;
      }
      const std::string& w = t.text;
      if (spec.is_end(w)) {
        ts.take();
        return Close::Ok;
      }
      if (const FieldSpec* f = spec.field(w)) {
        parse_field(ts, *f, ts.take(), st, seq);
        continue;
      }
      if (const StatementSpec* c = spec.child(w)) {
        if (static_cast<int>(chain_.size()) >= limits_.max_depth) {
          diags_.error(t.loc, "statements nested more than " +
                                  std::to_string(limits_.max_depth) + " levels deep");
          return Close::Abort;
        }
        Statement child;
        Close r = parse_statement(ts, *c, ts.take(), child);
        child.seq = seq++;
        st.children.push_back(std::move(child));
        if (r == Close::Abort) return Close::Abort;
        continue;
      }
      // Something that belongs to an enclosing level: this statement lacks its end.
      bool outer_end = false, outer_child = false;
      for (size_t i = 0; i + 1 < chain_.size(); ++i) {
        if (chain_[i].spec->is_end(w)) outer_end = true;
        if (chain_[i].spec->child(w) || chain_[i].spec->field(w)) outer_child = true;
      }
      // A file-level statement keyword (`point`, `surface`, ... where they are not
      // fields) also means the end keyword was forgotten.
      const StatementSpec* top = find_statement(w);
      bool starts_statement = is_resync_keyword(w) || (top && top->top_level);
      if (outer_end || outer_child || starts_statement) {
        diags_.error(t.loc, "expected " + q(spec.end_keyword()) + " to close " +
                                name_of(chain_.back()) + " (opened at " +
                                diags_.format_location(st.loc) + ") but found " + describe(t));
        return (outer_end || outer_child) ? Close::Ok : Close::Abort;
      }
      Token bad = ts.take();
      if (const StatementSpec* other = find_any_spec(bad.text)) {
        std::string where = other->top_level ? "at file level" : "inside " + parents_of(bad.text);
        diags_.error(bad.loc, q(bad.text) + " is not allowed inside " + std::string(spec.keyword) +
                                  " (only " + where + ")");
      } else {
        std::vector<std::string_view> names;
        for (const FieldSpec& f : spec.fields) names.push_back(f.name);
        for (const StatementSpec* c : spec.children) names.push_back(c->keyword);
        names.push_back(spec.end_keyword());
        std::string msg = "unknown field " + q(bad.text) + " in " + name_of(chain_.back());
        std::string_view near = suggest(bad.text, names);
        if (!near.empty()) msg += "; did you mean " + q(near) + "?";
        diags_.error(bad.loc, msg);
      }
      skip_args(ts);
    }
  }

  // "Did you mean" costs an edit distance per candidate; once the diagnostics list
  // is full the message is dropped anyway, so garbage input does not pay for it.
  std::string_view suggest(std::string_view word, const std::vector<std::string_view>& names) {
    if (diags_.all().size() >= Diagnostics::kMaxKept) return {};
    return closest_name(word, names);
  }

  // ---- file level ----
  void parse_include(Stream& ts, Token kw, int file) {
    const Token& t = ts.peek();
    if (t.kind != TokenKind::String && t.kind != TokenKind::Word) {
      diags_.error(t.loc, "include: expected a file name in quotes but found " + describe(t));
      return;
    }
    Token name = ts.take();
    fs::path target(name.text);
    if (target.is_relative()) target = fs::path(files_.path(file)).parent_path() / target;
    std::string resolved = target.lexically_normal().string();
    if (static_cast<int>(include_stack.size()) >= limits_.max_include_depth) {
      diags_.error(kw.loc, "include " + q(name.text) + ": includes nested more than " +
                               std::to_string(limits_.max_include_depth) + " levels deep");
      return;
    }
    if (!limits_.confine_to.empty() && !util::inside_folder(resolved, limits_.confine_to, nullptr)) {
      diags_.error(kw.loc, "include " + q(name.text) +
                               ": outside the scene's folder (--safe reads only the scene's folder and below)");
      return;
    }
    std::error_code ec;
    std::string canon = fs::weakly_canonical(target, ec).string();
    if (ec) canon = resolved;
    for (size_t i = 0; i < include_stack.size(); ++i) {
      if (include_stack[i].first == canon) {
        std::string chain;
        for (size_t j = i; j < include_stack.size(); ++j)
          chain += files_.path(include_stack[j].second) + " -> ";
        diags_.error(kw.loc, "include cycle: " + chain + resolved);
        return;
      }
    }
    bool ok = false, too_big = false;
    std::string why;
    std::string text = read_file(resolved, limits_.max_file_bytes, ok, too_big, &why);
    if (!ok) {
      diags_.error(kw.loc, too_big ? "include " + q(name.text) + ": file is larger than " +
                                         std::to_string(limits_.max_file_bytes >> 20) + " MB"
                           : !why.empty() ? "include " + q(name.text) + ": " + q(resolved) + " " + why
                                          : "cannot open include file " + q(name.text) +
                                                " (looked for " + q(resolved) + ")");
      return;
    }
    int idx = files_.add(resolved, kw.loc);
    include_stack.emplace_back(canon, idx);
    parse_text(text, idx);
    include_stack.pop_back();
  }

  void add_top(Statement&& st) {
    st.seq = static_cast<int>(out_.statements.size());
    out_.statements.push_back(std::move(st));
  }

  // After an error at file level: skip to the next word that starts a statement.
  void resync_top(Stream& ts) {
    for (;;) {
      const Token& t = ts.peek();
      if (t.kind == TokenKind::End) return;
      if (t.kind == TokenKind::Word && (find_statement(t.text) || is_directive(t.text))) return;
      ts.take();
    }
  }

  void parse_text(std::string_view text, int file) {
    Stream ts(text, file, diags_);
    for (;;) {
      const Token& t = ts.peek();
      if (t.kind == TokenKind::End) return;
      if (t.kind != TokenKind::Word) {
        diags_.error(t.loc, "expected a statement but found " + describe(t));
        ts.take();
        resync_top(ts);
        continue;
      }
      Token kw = ts.take();
      if (kw.text == "include") {
        parse_include(ts, std::move(kw), file);
      } else if (kw.text == "tclinit" || kw.text == "tclupdate") {
        const Token& body = ts.peek();
        if (body.kind != TokenKind::Dynamic) {
          diags_.error(body.loc, kw.text + ": expected '{' but found " + describe(body));
          continue;
        }
        TclBlock b;
        b.kind = kw.text == "tclinit" ? TclBlock::Kind::Init : TclBlock::Kind::Update;
        b.loc = kw.loc;
        b.script = ts.take().text;
        out_.tcl_blocks.push_back(std::move(b));
      } else if (const StatementSpec* spec = find_statement(kw.text); spec && spec->top_level) {
        Statement st;
        parse_statement(ts, *spec, std::move(kw), st);
        add_top(std::move(st));
      } else if (const StatementSpec* part = find_any_spec(kw.text)) {
        // e.g. `instance` or `vertex` at file level: parse it to skip it whole.
        diags_.error(kw.loc, q(kw.text) + " is only allowed inside " + parents_of(kw.text));
        Statement st;
        parse_statement(ts, *part, std::move(kw), st);
      } else if (ends_some_statement(kw.text)) {
        diags_.error(kw.loc, "unexpected " + q(kw.text) + ": no " + q(kw.text.substr(3)) +
                                 " statement is open");
      } else {
        std::vector<std::string_view> names{"include", "tclinit", "tclupdate"};
        for (const StatementSpec* s : all_statements())
          if (s->top_level) names.push_back(s->keyword);
        std::string msg = "unknown statement " + q(kw.text);
        std::string_view near = suggest(kw.text, names);
        if (!near.empty()) msg += "; did you mean " + q(near) + "?";
        diags_.error(kw.loc, msg);
        // Skip its block: to its own end keyword, or to the next file-level keyword.
        // `surface`, `point`, `light` and `crosssection` may be fields of the unknown
        // block, so they only count at the start of a line (column 1), where
        // file-level statements are written.
        std::string end = "end" + kw.text;
        for (;;) {
          const Token& n = ts.peek();
          if (n.kind == TokenKind::End) break;
          if (n.kind == TokenKind::Word && n.text == end) {
            ts.take();
            break;
          }
          if (n.kind == TokenKind::Word &&
              (is_resync_keyword(n.text) || (n.loc.col == 1 && find_statement(n.text) &&
                                             find_statement(n.text)->top_level)))
            break;
          ts.take();
        }
      }
    }
  }

  SourceFiles& files_;
  Diagnostics& diags_;
  ParseLimits limits_;
  SceneFile out_;
  std::vector<Frame> chain_;
};

SceneFile parse_with(std::string_view text, int file, SourceFiles& files, Diagnostics& diags,
                     const ParseLimits& limits, const std::string& path) {
  Parser p(files, diags, limits);
  std::error_code ec;
  std::string canon = fs::weakly_canonical(fs::path(path), ec).string();
  p.include_stack.emplace_back(ec ? path : canon, file);
  return p.run(text, file);
}

}  // namespace

SceneFile parse_file(const std::string& path, SourceFiles& files, Diagnostics& diags,
                     const ParseLimits& limits) {
  int file = files.add(path);
  bool ok = false, too_big = false;
  std::string why;
  std::string text = read_file(path, limits.max_file_bytes, ok, too_big, &why);
  if (!ok) {
    diags.error({file, 0, 0}, too_big ? "file is larger than " +
                                            std::to_string(limits.max_file_bytes >> 20) + " MB"
                              : !why.empty() ? why
                                             : "cannot open file");
    return {};
  }
  return parse_with(text, file, files, diags, limits, path);
}

SceneFile parse_string(std::string_view text, const std::string& name, SourceFiles& files,
                       Diagnostics& diags, const ParseLimits& limits) {
  int file = files.add(name);
  return parse_with(text, file, files, diags, limits, name);
}

}  // namespace slv::slf
