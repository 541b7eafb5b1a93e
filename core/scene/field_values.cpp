#include "scene/field_values.h"

#include <cmath>

#include "scene/fields.h"

namespace slv::scene {

FieldValues::FieldValues(const slf::StatementSpec& spec, const slf::Statement& st, std::string what,
                         Diagnostics& d)
    : spec_(&spec), what_(std::move(what)) {
  entries_.reserve(spec.fields.size());
  for (const slf::FieldSpec& fs : spec.fields) {
    Entry e;
    e.spec = &fs;
    for (double v : fs.defaults) e.defaults.push_back(make_number_slot(v));
    for (const slf::Field& f : st.fields) {
      if (f.name != fs.name || fs.role == slf::Role::Transform) continue;
      std::vector<Slot> slots = field_slots(f);
      // An id written SLF_NULL or SLF_INHERIT is no id.
      for (Slot& s : slots)
        if (!s.is_script() && is_null_word(s.text) && fs.args.front().type == slf::ValueType::Id) s.text.clear();
      if (!fs.repeats) e.occurrences.clear();
      e.occurrences.push_back(std::move(slots));
      e.arg_sizes.clear();
      for (const slf::Arg& a : f.args) e.arg_sizes.push_back(static_cast<uint32_t>(a.elems.size()));
    }
    if (fs.role == slf::Role::Kept && !e.occurrences.empty()) {
      const slf::Field* f = st.field(fs.name);
      if (d.once(st.keyword + ":unimplemented:" + std::string(fs.name)))
        d.warning(f->loc, st.keyword + " field '" + std::string(fs.name) +
                              "' is parsed and kept but not implemented; it has no effect");
    }
    entries_.push_back(std::move(e));
  }
}

const FieldValues::Entry& FieldValues::entry(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.spec->name == name) return e;
  throw std::logic_error(what_ + ": field '" + std::string(name) + "' is not declared for '" +
                         std::string(spec_ ? spec_->keyword : "?") + "' (slf/schema.cpp)");
}

std::span<const Slot> FieldValues::slots(std::string_view name) const {
  const Entry& e = entry(name);
  if (!e.occurrences.empty()) return e.occurrences.back();
  return e.defaults;
}

const Slot& FieldValues::scalar(std::string_view name) const { return scalar(index_of(name)); }

size_t FieldValues::index_of(std::string_view name) const {
  return static_cast<size_t>(&entry(name) - entries_.data());
}

const Slot& FieldValues::scalar(size_t index) const {
  const Entry& e = entries_.at(index);
  if (!e.occurrences.empty() && !e.occurrences.back().empty()) return e.occurrences.back().front();
  if (!e.defaults.empty()) return e.defaults.front();
  if (e.spec->args.front().type != slf::ValueType::Number && e.spec->args.front().type != slf::ValueType::Flag) {
    // Ids and strings read as an empty word when absent.
    static const Slot empty_word = [] {
      Slot s;
      s.source.kind = slf::Scalar::Kind::Word;
      return s;
    }();
    return empty_word;
  }
  throw std::logic_error(what_ + ": field '" + std::string(e.spec->name) + "' has no default (slf/schema.cpp)");
}

std::vector<std::span<const Slot>> FieldValues::arguments(std::string_view name) const {
  const Entry& e = entry(name);
  std::vector<std::span<const Slot>> out;
  if (e.occurrences.empty()) return out;
  std::span<const Slot> all = e.occurrences.back();
  size_t at = 0;
  for (uint32_t n : e.arg_sizes) {
    if (at + n > all.size()) break;
    out.push_back(all.subspan(at, n));
    at += n;
  }
  return out;
}

const std::vector<std::vector<Slot>>& FieldValues::occurrences(std::string_view name) const {
  return entry(name).occurrences;
}

bool FieldValues::declares(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.spec->name == name) return true;
  return false;
}

bool FieldValues::written(std::string_view name) const { return !entry(name).occurrences.empty(); }

std::string FieldValues::word(std::string_view name) const {
  for (const Slot& s : slots(name))
    if (s.source.kind == slf::Scalar::Kind::Word || s.source.kind == slf::Scalar::Kind::String)
      return is_null_word(s.text) ? std::string() : s.text;
  return {};
}

std::optional<int> FieldValues::checked_flag(std::string_view name, const std::type_info& type) const {
  const Entry& e = entry(name);
  if (!e.spec->family || !e.spec->enum_type || *e.spec->enum_type != type)
    throw std::logic_error(what_ + ": field '" + std::string(name) + "' is not declared as that enum");
  const Slot& s = scalar(name);
  if (e.spec->family->implements(s.number)) return static_cast<int>(s.number);
  return std::nullopt;
}

int FieldValues::flag_value(std::string_view name, const std::type_info& type) const {
  if (std::optional<int> v = checked_flag(name, type)) return *v;
  const Entry& e = entry(name);
  if (e.defaults.empty()) throw std::logic_error(what_ + ": flag '" + std::string(name) + "' has no default");
  return static_cast<int>(e.defaults.front().number);
}

void FieldValues::report_flag_values(Diagnostics& d) {
  for (ScriptedFlag& f : scripted_flags_) {
    if (f.slot->version == f.checked_version) continue;
    f.checked_version = f.slot->version;
    if (!f.slot->has_number) continue;  // not valued yet, or not a number (reported by the slot)
    if (std::optional<std::string> msg = f.spec->family->problem(f.slot->number, what_, f.spec->name, f.slot->text))
      d.warning_once(f.slot->source.loc, *msg);
  }
}

void FieldValues::collect(SlotTable& t) {
  scripted_flags_.clear();
  for (Entry& e : entries_) {
    if (e.spec->role == slf::Role::Transform) continue;  // the instance's TransformOps hold those
    for (std::vector<Slot>& occ : e.occurrences)
      for (Slot& s : occ) {
        t.add(&s);
        if (e.spec->family && s.is_script()) scripted_flags_.push_back({&s, e.spec});
      }
  }
  if (!scripted_flags_.empty()) t.add_flag_owner(this);
}

uint64_t FieldValues::signature(slf::Role role) const {
  uint64_t h = 0x51f15e + static_cast<uint64_t>(role);
  for (const Entry& e : entries_) {
    if (e.spec->role != role) continue;
    h = mix(h, e.occurrences.size());
    for (const std::vector<Slot>& occ : e.occurrences)
      for (const Slot& s : occ) h = mix(h, s.version);
  }
  return h;
}

}  // namespace slv::scene
