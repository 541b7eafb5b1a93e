// Reading a Statement's scalars into slots. The parser has already checked each
// field's shape against its declaration, so these readers only convert; FieldValues
// (field_values.h) uses them for every declared field.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/slot.h"
#include "slf/ast.h"

namespace slv::scene {

// All scalars of a field's arguments, flattened: `rotate (0 0 1)(30)` -> 4 slots.
std::vector<Slot> field_slots(const slf::Field& f);

// "", SLF_NULL or SLF_INHERIT (also with a `$`): no id, no value, "inherit".
bool is_null_word(const std::string& w);

// A texture coordinate `( u v [w] )` (w = 0 when absent; nothing given reads as 0).
glm::dvec3 texture_coordinate(std::span<const Slot> s);

// The words of a list argument (`( p0 p1 p2 )`), e.g. a face's points.
std::vector<std::string> list_words(const slf::Arg& a);

}  // namespace slv::scene
