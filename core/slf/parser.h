// The .slf parser: text -> SceneFile (ast.h), driven by the statement table in
// schema.h. It checks the grammar only (statement shapes, field names, argument
// counts); names are resolved and values evaluated later by the scene builder.
//
// Errors never stop it: every error in a file is reported to Diagnostics with its
// file:line:col (and include chain), the parser skips to the next field, end keyword
// or statement it recognizes, and the statements it could read are returned. No input
// crashes it, hangs it, or makes it use memory out of proportion to the input.
#pragma once

#include <string>
#include <string_view>

#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::slf {

struct ParseLimits {
  int max_depth = 256;               // nested statement blocks
  int max_include_depth = 32;        // include within include within ...
  size_t max_file_bytes = 256u << 20;  // a larger file is refused, not read
  // --safe: includes only from this folder and below ("" = anywhere). A refused file is
  // not opened, so nothing of it can be quoted.
  std::string confine_to;
};

// Parses the file at `path` (added to `files`), expanding includes relative to the
// including file's directory. `diags` should have been constructed with `&files` so
// that messages carry file names.
SceneFile parse_file(const std::string& path, SourceFiles& files, Diagnostics& diags,
                     const ParseLimits& limits = {});

// Parses `text` as if it were a file named `name` (includes resolve relative to the
// directory part of `name`, or the working directory if it has none).
SceneFile parse_string(std::string_view text, const std::string& name, SourceFiles& files,
                       Diagnostics& diags, const ParseLimits& limits = {});

}  // namespace slv::slf
