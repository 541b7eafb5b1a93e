// The statement declarations: every statement kind of the SLIDE language, declared
// once. A declaration gives the keyword, the positional arguments, the child
// statements, and for every field its argument shape, its default, its flag family
// (flags.h: the SLF_ names, their numbers, the C++ enum it reads as) and its role in
// dirty tracking (topology, geometry or view input, or read by the frame builder).
//
// From this one table come: the grammar of the .slf parser (parser.h) and of the Tcl
// `slide create/set/get` options (command.h), the range check of every flag field
// (scene/literal_checks.h at the literal, scene::FieldValues for dynamic values), the
// slots of every node with their change signatures (scene/field_values.h), and the
// node factory's keys (scene/node_factory.cpp refuses a keyword declared nowhere).
// See docs/architecture.md, "Adding a field".
#pragma once

#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "slf/flags.h"

namespace slv::slf {

// What a scalar slot should hold. Checked loosely by the parser (a string where a
// number belongs is an error; a word is accepted anywhere a number is, since flags
// like SLF_INFINITY are words); the scene builder does the real conversion.
enum class ValueType { Any, Number, Flag, Id, String };

// One argument: a bare scalar, or a parenthesized list of `min..max` scalars.
struct ArgShape {
  bool list = false;
  int min = 1, max = 1;    // list element counts; max < 0 = unbounded
  bool scalar_ok = false;  // a list of one that may also be written bare (rotate's angle)
  ValueType type = ValueType::Any;
  std::string_view hint;   // how it is written, for messages: "( x y z )"
  bool keyword_ok = false; // a word here is a value even if it is a keyword
                           // (crosssection's `type polyline pl1`)
  std::string_view doc_name;  // a positional id's name in the reference: WINDOW, TARGET

  std::string describe() const;  // the hint, or a generic rendering
  bool count_ok(int n) const { return n >= min && (max < 0 || n <= max); }
};

// What a field's change means to the node that reads it (scene::GeometryNode's
// refresh compares the fields of each role separately).
enum class Role : unsigned char {
  Topology,  // a change rebuilds the node's topology: a type, a level count
  Geometry,  // a change moves positions only: a height, a width
  View,      // a change redraws only what the node draws beside its result: overlays
  Frame,     // read where it is used, not by the node: surface, shading, camera, light
  Kept,      // parsed and kept, not implemented: warns once where it is written
  Transform, // translate, scale, rotate: applied in written order among lookat blocks,
             // so the instance reads them from the statement itself
};

// `name arg...`: args[i] is the shape of argument i; the last shape repeats, so
// `texture` is one list shape with 1..4 arguments.
struct FieldSpec {
  FieldSpec(std::string_view name_, std::vector<ArgShape> args_, int min_args_ = 1, int max_args_ = 1)
      : name(name_), args(std::move(args_)), min_args(min_args_), max_args(max_args_) {}

  std::string_view name;
  std::vector<ArgShape> args;
  int min_args = 1, max_args = 1;
  Role role = Role::Frame;
  // The value of each scalar when the field is absent (empty: nothing, e.g. an id).
  std::vector<double> defaults;
  const FlagFamily* family = nullptr;       // flag fields: the values it may take
  const std::type_info* enum_type = nullptr;  // ... and the C++ enum it reads as
  bool repeats = false;  // each occurrence adds (generalface `contour`), none overwrites
  // No default on purpose: the node asks whether it is written (a vertex without
  // `normal` gets one made).
  bool optional = false;

  const ArgShape& shape(int i) const {
    return args[static_cast<size_t>(i) < args.size() ? static_cast<size_t>(i) : args.size() - 1];
  }
};

// What kind of node a statement makes (for the scene builder's dispatch and for
// "not yet supported" reporting).
enum class Category {
  Attribute,  // surface, point, face: referenced by id, never instanced
  Geometry,   // object, mesh, convexhull, terrain, generalface, curves, primitives
  Container,  // group, subdivision, offset, dual, mirror, arealight, CSG: instance children
  Camera,
  Light,
  Display,    // window, viewport, render, fog
  Part,       // a child block: instance, lookat, mesh vertices/facets/..., sweep blocks
};

struct StatementSpec {
  std::string_view keyword;
  Category category = Category::Geometry;
  bool has_id = true;
  std::vector<ArgShape> positional;          // after the id
  std::vector<FieldSpec> fields;
  std::vector<const StatementSpec*> children;  // statements allowed inside
  std::vector<std::string_view> end_keywords;  // [0] is the canonical "end<keyword>"
  bool top_level = true;    // may appear at file level
  bool implemented = true;  // false: parsed and kept, built by a later issue
  std::string_view parent;  // for child specs: the statement they belong to

  const FieldSpec* field(std::string_view name) const;
  const StatementSpec* child(std::string_view keyword) const;
  bool is_end(std::string_view word) const;
  std::string_view end_keyword() const { return end_keywords.front(); }
};

// The top-level statement with this keyword, or nullptr ("instance" is found too,
// since `slide create instance` builds one; its spec has top_level = false).
const StatementSpec* find_statement(std::string_view keyword);

// Every top-level-or-instance statement spec, in table order.
const std::vector<const StatementSpec*>& all_statements();

// Keywords that begin a statement at file level but are never a field or child
// name anywhere (so the parser can resynchronize on them after an error):
// group, object, camera, ... but not surface, light, point or crosssection.
bool is_resync_keyword(std::string_view word);

// File-level directives handled by the parser itself.
inline bool is_directive(std::string_view w) {
  return w == "include" || w == "tclinit" || w == "tclupdate";
}

// The candidate closest to `word` by edit distance (case-insensitive), if it is
// close enough to be a plausible typo; empty otherwise.
std::string_view closest_name(std::string_view word,
                              const std::vector<std::string_view>& candidates);

}  // namespace slv::slf
