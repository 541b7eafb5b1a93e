// The scene description a .slf file (or a `slide create` command) turns into.
//
// The parser knows the grammar (which fields a statement has and how many arguments
// each takes, from schema.h) but does not evaluate anything: a Tcl dynamic value
// `{ ... }` or macro `%{ ... }%` is kept as its source text and location, and
// evaluated later through the scene's expression evaluator (implemented by tcl/).
// The same Statement is produced by `slide create`, so the scene builder has one
// input format.
#pragma once

#include <string>
#include <vector>

#include "util/diagnostics.h"

namespace slv::slf {

// One scalar slot: a literal or Tcl text to evaluate later.
struct Scalar {
  enum class Kind {
    Number,   // a numeric literal; `number` holds it
    Word,     // an id, a path (a.b.c), a bare flag word (SLF_SOLID), or $SLF_NAME
    String,   // a double-quoted string; `text` holds it unescaped
    Dynamic,  // `{ script }`: evaluated every frame; `text` is the script (no braces)
    Macro,    // `%{ script }%`: evaluated once after tclinit; `text` is the script
  };
  Kind kind = Kind::Number;
  double number = 0.0;
  std::string text;
  SourceLoc loc;

  bool is_literal() const { return kind != Kind::Dynamic && kind != Kind::Macro; }
};

// A field argument: either one bare scalar, or a parenthesized list of scalars
// (`( 1 0 0 )`, `( p0 p1 p2 )`, `( {expr $x} 2 3 )`).
struct Arg {
  bool is_list = false;
  std::vector<Scalar> elems;  // exactly one when !is_list
  SourceLoc loc;
};

// `name arg arg ...` inside a statement, e.g. `color (1 0 0)`, `rotate (0 0 1)(30)`.
struct Field {
  std::string name;
  std::vector<Arg> args;
  SourceLoc loc;
  int seq = 0;  // position among the parent's fields and children, in written order
};

// `keyword id positional... fields... children... endkeyword`.
// Children are nested statements: instances in a group, vertices and facets in a
// mesh, `lookat` blocks in an instance. `seq` orders fields and children together,
// which matters for instance transforms (translate/rotate/scale fields and lookat
// children apply in written order).
struct Statement {
  std::string keyword;
  std::string id;  // empty for statements without one
  SourceLoc loc;   // of the keyword
  SourceLoc id_loc;
  std::vector<Arg> positional;  // e.g. render: viewport camera-path root-path
  std::vector<Field> fields;
  std::vector<Statement> children;
  int seq = 0;

  // The last field with this name, or nullptr (a repeated field overwrites).
  const Field* field(std::string_view name) const;
  // Every field with this name, in order (for fields that accumulate).
  std::vector<const Field*> fields_named(std::string_view name) const;
};

// `base` with each field of `update` replacing the fields of that name, the updated
// ones written last (so they apply after the others, as `slide set` means).
Statement with_fields_replaced(const Statement& base, const std::vector<Field>& update);

// tclinit / tclupdate blocks, in file order.
struct TclBlock {
  enum class Kind { Init, Update };
  Kind kind = Kind::Init;
  std::string script;
  SourceLoc loc;
};

// A whole parsed scene: the top-level statements in file order (includes expanded)
// and the Tcl blocks.
struct SceneFile {
  std::vector<Statement> statements;
  std::vector<TclBlock> tcl_blocks;
};

}  // namespace slv::slf
