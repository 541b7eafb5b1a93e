// Bare words where the schema expects a number or a flag: only the SLF_ constants
// (spec 11.1) have a value there; any other word (`foo`, `Inf`, `NaN`, a misspelt flag)
// would silently read as 0, so it is reported instead, at the word.
#pragma once

#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::scene {

// Reports every such word of `st` and its child statements (mesh vertices, instances,
// ...) as an error; returns how many. Statements without a schema entry, and those
// parsed but not built (`implemented` false: sweeps, curves), pass.
size_t report_unknown_number_words(const slf::Statement& st, Diagnostics& diags);

}  // namespace slv::scene
