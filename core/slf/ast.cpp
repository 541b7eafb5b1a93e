// The two lookups declared in ast.h.
#include "slf/ast.h"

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

}  // namespace slv::slf
