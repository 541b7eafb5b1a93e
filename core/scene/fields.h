// Reading a Statement's fields into slots. The parser has already checked each
// field's shape against the schema, so these readers only convert; they stay
// lenient (a missing element reads as 0) so a statement built by Tcl cannot crash them.
#pragma once

#include <string>
#include <vector>

#include "scene/slot.h"
#include "slf/ast.h"
#include "util/diagnostics.h"

namespace slv::scene {

// All scalars of a field's arguments, flattened: `rotate (0 0 1)(30)` -> 4 slots.
std::vector<Slot> field_slots(const slf::Field& f);

// The last field `name`, flattened into exactly n slots (padded with `fill`), or the
// defaults if the statement has no such field.
std::vector<Slot> read_vec(const slf::Statement& st, std::string_view name, size_t n,
                           std::initializer_list<double> defaults);

// A one-scalar field, or a literal default.
Slot read_scalar(const slf::Statement& st, std::string_view name, double def);

// "", SLF_NULL or SLF_INHERIT (also with a `$`): no id, no value, "inherit".
bool is_null_word(const std::string& w);

// A one-word field (an id: `surface sRed`), or "" if absent. SLF_INHERIT / SLF_NULL
// read as "".
std::string read_word(const slf::Statement& st, std::string_view name);
Slot read_word_slot(const slf::Statement& st, std::string_view name);

// Warns once per statement kind and field, for each of `fields` the statement sets:
// fields slideview parses and keeps (the 2015 viewer's extras) but does not implement.
void warn_unimplemented(const slf::Statement& st, std::initializer_list<const char*> fields, Diagnostics& d);

// The 2015 viewer's extra terrain/generalface fields (spec 11.3).
inline constexpr std::initializer_list<const char*> kExtraTerrainFields = {
    "cleanupcontour", "millingcontour", "individualvoronoimin", "individualvoronoimax",
    "drawindividualvoronoi", "drawvoronoi", "drawheight", "drawmillingcontour"};

// The words of a list argument (`( p0 p1 p2 )`), e.g. a face's points.
std::vector<std::string> list_words(const slf::Arg& a);

}  // namespace slv::scene
