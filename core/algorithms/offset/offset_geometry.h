// The geometric ingredients of the offsets, computed from the input positions over the
// flat arrays of InputTopology: vertex normals, rim mitres and facet inset mitres.
// Each is linear-time and allocation-free once the outputs are sized.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "algorithms/offset/input_topology.h"

namespace slv::algo::offset_detail {

// Angle-weighted vertex normals (each facet corner contributes its corner normal
// weighted by the corner angle; Thuermer and Wuethrich 1998). A vertex whose weights
// cancel falls back to its area-weighted normal, then to +Z. Vertices on no facet get 0.
// Large inputs sum half the facets in a second thread, into `second_sum` (scratch kept
// by the caller between frames).
void vertex_normals(const std::vector<glm::dvec3>& pos, const InputTopology& t,
                    std::vector<glm::dvec3>& normal, std::vector<glm::dvec3>& second_sum);

// Per boundary corner: the outward mitre direction in the vertex's tangent plane, scaled
// so that pos + w * mitre lies at distance w from both boundary edges' outward offset
// lines (the offset lines' intersection). Capped at kMitreLimit for spikes.
void rim_mitres(const std::vector<glm::dvec3>& pos, const InputTopology& t,
                const std::vector<glm::dvec3>& normal, std::vector<glm::dvec3>& mitre);

// Per facet corner: the inward mitre in the facet's plane (Newell normal), so that
// pos + w * mitre is where the two edges' lines offset inward by w meet. ok[c] = 0 when
// the corner has no such point (a zero-length edge or a 180-degree spike).
// facet_normal[f]: the facet's unit Newell normal (0 for a zero-area facet).
void inset_mitres(const std::vector<glm::dvec3>& pos, const InputTopology& t,
                  std::vector<glm::dvec3>& mitre, std::vector<uint8_t>& ok,
                  std::vector<glm::dvec3>& facet_normal);

// True if facet f's hole inset by width > 0 is a proper polygon: every inset edge
// keeps its direction, every inset corner lies strictly inside the facet and the inset
// polygon has positive area (all in the facet's plane). Otherwise the facet is "too
// small for the hole" and stays solid.
// `scratch` is reused between calls (no allocation per facet).
struct HoleScratch {
  std::vector<glm::dvec2> outer, inner;
};
bool hole_fits(const std::vector<glm::dvec3>& pos, const InputTopology& t, size_t f,
               const std::vector<glm::dvec3>& mitre, const std::vector<uint8_t>& ok,
               const std::vector<glm::dvec3>& facet_normal, double width,
               HoleScratch& scratch);

inline constexpr double kMitreLimit = 4.0;

// Items (facets, vertices) from which the per-frame loops split between two threads.
inline constexpr size_t kParallelItems = 20000;

}  // namespace slv::algo::offset_detail
