// Building a Statement from a Tcl `slide create TYPE ID ...` call, with the same
// statement table as the .slf parser, so the scene builder has one input format.
//
//   slide create point p1 {1 2 {expr $x}}         -> point p1 ( 1 2 {expr $x} )
//   slide create surface S -color {1 0 0}          -> surface S color ( 1 0 0 )
//   slide create terrain T {p1 p2} -type {expr $o(type)} -solid 1
//   slide create generalface G {p..} -contours {{p..} {p..}}   -> contour fields
//   slide create instance I G T -xforms {{rotate (0 0 1) 30} {translate (1 0 0)}}
//
// This file has no Tcl dependency: the caller (tcl/) passes the words Tcl already
// split. Values that are Tcl lists are split here with Tcl's list rules.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::slf {

// `keyword` is the TYPE word; `words` are the Tcl words after it (the id first).
// Positional forms follow spec 5.2 and the schema; positional arguments may be
// left out (`slide create generalface G -type ...`, `slide set viewport vp -origin
// {..}`), and the scene builder reports a statement that lacks one it needs. `-option value...` sets the
// field of that name; a field with several arguments (`-frustum {..} {..}`,
// `-bitmap "f.gif" SLF_TEXMAP`) takes the following words that are not options.
// Scalars: a number is a Number, a bare word a Word, a string-typed field a String,
// anything else a Dynamic value (one level of braces stripped).
//
// Instances: `instance IID GROUP TARGET` gives keyword "instance", id = IID, a field
// `id IID` (as in the file form), positional [TARGET], and one extra field
// `parent GROUP` (the only field not in the file grammar: a file instance is
// nested in its group instead). `-xforms` elements become translate/scale/rotate
// fields (or lookat children) in order.
//
// Errors go to `diags` at `loc`, naming the type, the id and the option; the
// statement is returned only when there were none.
std::optional<Statement> statement_from_command(std::string_view keyword,
                                                const std::vector<std::string>& words,
                                                SourceLoc loc, Diagnostics& diags);

// Splits a Tcl list (Tcl_SplitList rules: braces, quotes, backslashes). Returns
// false with a message in `error` for a malformed list.
bool split_tcl_list(std::string_view list, std::vector<std::string>& out, std::string& error);

}  // namespace slv::slf
