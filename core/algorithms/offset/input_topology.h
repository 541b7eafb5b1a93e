// The offset algorithms' view of their input: facet corner lists and boundary loops,
// read once from the quad-edge mesh per topology build, so the per-frame geometry pass
// runs over flat arrays instead of walking the edge algebra.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "quadedge/mesh.h"

namespace slv::algo::offset_detail {

struct InputTopology {
  size_t vertex_count = 0;                // the input's vertex index space
  size_t edge_count = 0, face_count = 0;  // the input's counts (to detect a new topology)
  std::vector<uint32_t> facet_start;      // F + 1 offsets into facet_vertex
  std::vector<qe::Index> facet_vertex;    // corners, in the facet's own (Lnext) order
  std::vector<qe::Index> facet_face;      // per facet: the input face index
  std::vector<uint8_t> vertex_used;       // per input vertex: 1 if on some facet
  // Boundary loops, each listed in the direction of the facets along it (so boundary
  // edge (loop[i], loop[i+1]) is also an edge of a facet in that direction).
  std::vector<uint32_t> loop_start;       // L + 1 offsets into loop_vertex
  std::vector<qe::Index> loop_vertex;
  std::vector<qe::Index> loop_face;       // per boundary corner i: input face of the
                                          // facet on edge (loop[i], loop[i+1])

  size_t facet_count() const { return facet_start.empty() ? 0 : facet_start.size() - 1; }
  size_t loop_count() const { return loop_start.empty() ? 0 : loop_start.size() - 1; }
};

// Reads the facets (non-hole faces) and boundary loops (hole faces) of a mesh. Corrupt
// orbits (longer than the edge count) are skipped rather than followed forever.
InputTopology extract_topology(const qe::Mesh& mesh);

}  // namespace slv::algo::offset_detail
