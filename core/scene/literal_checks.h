// Checks on a statement's literal values that the schema's shapes cannot express, made
// when the scene takes the statement (file or `slide create`), each reported at the value:
//  - a bare word where a number or a flag goes must be an SLF_ constant (spec 11.1); any
//    other word (`foo`, `Inf`, `NaN`, a misspelt flag) would silently read as 0: error;
//  - a flag field's number must be one of its declared family's values (`shading 99`,
//    `lod 55`, a light `type 7`): warning; the node uses the field's default.
// (Dynamic values get the same check, with the same message, when a node reads them:
// FieldValues::flag.)
#pragma once

#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::scene {

// Checks `st` and its child statements (mesh vertices, instances, ...); returns how many
// problems it reported. Statements without a schema entry, and those parsed but not
// built (`implemented` false: sweeps, curves), pass.
size_t check_literals(const slf::Statement& st, Diagnostics& diags);

}  // namespace slv::scene
