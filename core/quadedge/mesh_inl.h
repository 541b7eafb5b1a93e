// Template members of qe::Mesh (included at the end of mesh.h).
#pragma once

#include <vector>

namespace slv::qe {

// Every Lnext orbit of primal quarter-edges becomes one face. The callback receives
// one quarter-edge of the orbit (the lowest-numbered one) and returns true when the
// orbit is a hole (a boundary loop, the outer face of a triangulation, ...).
// Old faces and their attributes are discarded; face_surface is reset to -1.
template <class IsHoleOrbit>
void Mesh::rebuild_faces(IsHoleOrbit&& is_hole_orbit) {
  face_hole.clear();
  face_surface.clear();
  face_edge_.clear();
  std::vector<uint8_t> seen(onext_.size() / 2, 0);  // one flag per primal quarter-edge
  const size_t edges = edge_capacity();
  for (Index ed = 0; ed < edges; ++ed) {
    if (!edge_alive(ed)) continue;
    for (QEdge start : {primal(ed), sym(primal(ed))}) {
      if (seen[start >> 1]) continue;
      const bool hole = is_hole_orbit(start);
      const Index f = add_face(hole);
      QEdge e = start;
      do {
        seen[e >> 1] = 1;
        org_[invrot(e)] = f;
        e = lnext(e);
      } while (e != start);
      face_edge_[f] = start;
    }
  }
}

}  // namespace slv::qe
