// A node's fields as slots, made from its statement and its declaration (slf/schema.h):
// every declared field gets its slots (the written scalars, or the declared defaults),
// all of them reach the slot table, and the change signature of each role mixes the
// versions of that role's slots. A node never names a default or lists its slots:
//
//   const Slot& subdivisions_ = fields_.scalar("subdivisions");   // declared default 0
//   algo::Scheme s = fields_.flag<algo::Scheme>("type");          // range-checked
//
// Asking for a field the declaration does not have, or reading a flag as an enum other
// than the one declared, is a programming error (std::logic_error), which the test that
// builds every declared statement kind catches.
#pragma once

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "scene/slot.h"
#include "slf/ast.h"
#include "slf/schema.h"
#include "util/diagnostics.h"

namespace slv::scene {

class FieldValues {
 public:
  FieldValues() = default;
  // `what` names the owner in messages ("terrain T"). Fields with Role::Kept that the
  // statement writes are warned about once per statement kind and field.
  FieldValues(const slf::StatementSpec& spec, const slf::Statement& st, std::string what, Diagnostics& d);

  const slf::StatementSpec* spec() const { return spec_; }
  const std::string& what() const { return what_; }

  // The slots of the field's last occurrence (all its scalars, flattened), or its
  // defaults when the statement does not write it; empty when it has neither.
  std::span<const Slot> slots(std::string_view name) const;
  // The first of them; a field with neither a value nor a default is a logic_error.
  const Slot& scalar(std::string_view name) const;
  // The same by the field's place in the declaration (index_of, looked up once), for
  // what is read every frame (an instance's attributes in the frame builder).
  size_t index_of(std::string_view name) const;
  const Slot& scalar(size_t index) const;
  // The slots of the field's last occurrence, one span per written argument (a list
  // or a scalar): `texture (0 0) (1 1 0)` gives spans of 2 and 3. Empty when absent.
  std::vector<std::span<const Slot>> arguments(std::string_view name) const;
  // Every occurrence of a repeating field (generalface `contour`), in written order.
  const std::vector<std::vector<Slot>>& occurrences(std::string_view name) const;
  bool written(std::string_view name) const;
  bool declares(std::string_view name) const;
  // An id or a string ("" for SLF_NULL and SLF_INHERIT, or when absent).
  std::string word(std::string_view name) const;

  // A flag field as its declared enum; a value outside the field's family reads as the
  // declared default. (Such a value is warned about once, at the value, with the same
  // message for every flag field: literals when the statement is taken,
  // scene/literal_checks.h; dynamic values as they change, report_flag_values.)
  template <class E>
  E flag(std::string_view name) const {
    return static_cast<E>(flag_value(name, typeid(E)));
  }
  // The same for a field declared without a default: nothing when it is not written
  // or its value is out of range.
  template <class E>
  std::optional<E> flag_if_written(std::string_view name) const {
    if (!written(name)) return std::nullopt;
    std::optional<int> v = checked_flag(name, typeid(E));
    if (!v) return std::nullopt;
    return static_cast<E>(*v);
  }

  // Hands every scripted slot to the table.
  void collect(SlotTable& t);
  // Warns once about each dynamic flag value outside its family, when it changes to it
  // (Scene::refresh calls this for every node, every frame: it looks only at the
  // scripted flag slots that collect() found).
  void report_flag_values(Diagnostics& d);
  // The versions of every slot of the fields with this role, mixed.
  uint64_t signature(slf::Role role) const;

 private:
  struct Entry {
    const slf::FieldSpec* spec = nullptr;
    std::vector<std::vector<Slot>> occurrences;  // as written; empty when absent
    std::vector<uint32_t> arg_sizes;             // the last occurrence's, per argument
    std::vector<Slot> defaults;
  };
  const Entry& entry(std::string_view name) const;
  int flag_value(std::string_view name, const std::type_info& type) const;
  std::optional<int> checked_flag(std::string_view name, const std::type_info& type) const;

  struct ScriptedFlag {
    const Slot* slot;
    const slf::FieldSpec* spec;
    uint64_t checked_version = 0;
  };
  const slf::StatementSpec* spec_ = nullptr;
  std::string what_;
  std::vector<Entry> entries_;
  std::vector<ScriptedFlag> scripted_flags_;
};

}  // namespace slv::scene
