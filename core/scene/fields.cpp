#include "scene/fields.h"

namespace slv::scene {

std::vector<Slot> field_slots(const slf::Field& f) {
  std::vector<Slot> out;
  for (const slf::Arg& a : f.args)
    for (const slf::Scalar& s : a.elems) out.push_back(make_slot(s));
  return out;
}

glm::dvec3 texture_coordinate(std::span<const Slot> s) {
  glm::dvec3 t(0.0);
  for (size_t i = 0; i < s.size() && i < 3; ++i) t[static_cast<glm::length_t>(i)] = s[i].number;
  return t;
}

bool is_null_word(const std::string& w) {
  return w.empty() || w == "SLF_INHERIT" || w == "SLF_NULL" || w == "$SLF_INHERIT" || w == "$SLF_NULL";
}

std::vector<std::string> list_words(const slf::Arg& a) {
  std::vector<std::string> out;
  for (const slf::Scalar& s : a.elems) out.push_back(s.text);
  return out;
}

}  // namespace slv::scene
