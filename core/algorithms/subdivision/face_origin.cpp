#include "algorithms/subdivision/face_origin.h"

namespace slv::algo::subdiv {

bool has_face_surfaces(const std::vector<int32_t>& face_surface) {
  for (int32_t s : face_surface)
    if (s != -1) return true;
  return false;
}

void primal_child_origins(const Level& p, Split split, std::vector<uint32_t>& out) {
  if (p.face_origin.empty()) {
    out.clear();
    return;
  }
  const uint32_t nf = p.face_count();
  if (split == Split::Quad) {
    // Child face k is the quad at parent corner k.
    big_resize(out, p.face_verts.size());
    for (uint32_t f = 0; f < nf; ++f)
      for (uint32_t k = p.face_begin[f]; k < p.face_begin[f + 1]; ++k) out[k] = p.face_origin[f];
  } else {
    // Children 4f .. 4f+3: the three corner triangles and the middle one of face f.
    big_resize(out, 4 * size_t(nf));
    for (uint32_t f = 0; f < nf; ++f)
      for (uint32_t k = 0; k < 4; ++k) out[4 * size_t(f) + k] = p.face_origin[f];
  }
}

void surfaces_of_origins(const std::vector<uint32_t>& origin, const std::vector<int32_t>& control_surface,
                         std::vector<int32_t>& face_surface) {
  if (face_surface.size() < origin.size()) face_surface.resize(origin.size(), -1);
  for (size_t f = 0; f < origin.size(); ++f)
    face_surface[f] = facet_of(origin[f]) < control_surface.size() ? control_surface[facet_of(origin[f])] : -1;
}

}  // namespace slv::algo::subdiv
