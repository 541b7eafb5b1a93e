#include "scene/fields.h"

namespace slv::scene {

std::vector<Slot> field_slots(const slf::Field& f) {
  std::vector<Slot> out;
  for (const slf::Arg& a : f.args)
    for (const slf::Scalar& s : a.elems) out.push_back(make_slot(s));
  return out;
}

std::vector<Slot> read_vec(const slf::Statement& st, std::string_view name, size_t n,
                           std::initializer_list<double> defaults) {
  std::vector<Slot> out;
  if (const slf::Field* f = st.field(name)) out = field_slots(*f);
  std::vector<double> d(defaults);
  while (out.size() < n) out.push_back(make_number_slot(out.size() < d.size() ? d[out.size()] : 0.0));
  out.resize(n);
  return out;
}

Slot read_scalar(const slf::Statement& st, std::string_view name, double def) {
  if (const slf::Field* f = st.field(name)) {
    std::vector<Slot> v = field_slots(*f);
    if (!v.empty()) return v.front();
  }
  return make_number_slot(def);
}

bool is_null_word(const std::string& w) {
  return w.empty() || w == "SLF_INHERIT" || w == "SLF_NULL" || w == "$SLF_INHERIT" ||
         w == "$SLF_NULL";
}

std::string read_word(const slf::Statement& st, std::string_view name) {
  if (const slf::Field* f = st.field(name))
    for (const slf::Arg& a : f->args)
      for (const slf::Scalar& s : a.elems)
        if (s.kind == slf::Scalar::Kind::Word || s.kind == slf::Scalar::Kind::String)
          return is_null_word(s.text) ? std::string() : s.text;
  return {};
}

Slot read_word_slot(const slf::Statement& st, std::string_view name) {
  if (const slf::Field* f = st.field(name)) {
    std::vector<Slot> v = field_slots(*f);
    if (!v.empty()) {
      if (!v.front().is_script() && is_null_word(v.front().text)) v.front().text.clear();
      return v.front();
    }
  }
  Slot s;
  s.source.kind = slf::Scalar::Kind::Word;
  return s;
}

void warn_unimplemented(const slf::Statement& st, std::initializer_list<const char*> fields, Diagnostics& d) {
  for (const char* f : fields)
    if (const slf::Field* fld = st.field(f))
      if (d.once(st.keyword + ":unimplemented:" + f))
        d.warning(fld->loc, st.keyword + " field '" + f + "' is parsed and kept but not implemented; it has no effect");
}

std::vector<std::string> list_words(const slf::Arg& a) {
  std::vector<std::string> out;
  for (const slf::Scalar& s : a.elems) out.push_back(s.text);
  return out;
}

}  // namespace slv::scene
