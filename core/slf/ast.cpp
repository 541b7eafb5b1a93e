// The lookups and the one edit (slide set) declared in ast.h.
#include "slf/ast.h"

#include <algorithm>

namespace slv::slf {

const Field* Statement::field(std::string_view name) const {
  for (auto it = fields.rbegin(); it != fields.rend(); ++it)
    if (it->name == name) return &*it;
  return nullptr;
}

std::vector<const Field*> Statement::fields_named(std::string_view name) const {
  std::vector<const Field*> out;
  for (const Field& f : fields)
    if (f.name == name) out.push_back(&f);
  return out;
}

Statement with_fields_replaced(const Statement& base, const std::vector<Field>& update) {
  Statement out = base;
  int seq = 0;  // after everything written so far, fields and children alike
  for (const Field& f : out.fields) seq = std::max(seq, f.seq + 1);
  for (const Statement& c : out.children) seq = std::max(seq, c.seq + 1);
  for (const Field& f : update) std::erase_if(out.fields, [&](const Field& o) { return o.name == f.name; });
  for (const Field& f : update) {
    out.fields.push_back(f);
    out.fields.back().seq = seq++;
  }
  return out;
}

}  // namespace slv::slf
