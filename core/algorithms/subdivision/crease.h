// OpenSubdiv's crease rules (Sdc::Crease), shared by every scheme: the vertex rule
// from the vertex sharpness and its incident edge sharpnesses, and the fractional
// weight that blends the parent rule with the child rule when a semi-sharp feature
// runs out during this level (docs/nodes-subdivision.md, "Sharpness").
#pragma once

#include <cstdint>

namespace slv::algo::subdiv {

enum class Rule : uint8_t { Smooth, Dart, Crease, Corner };

// Corner if the vertex is sharp; else by the number of sharp (> 0) incident edges:
// 0 Smooth, 1 Dart, 2 Crease, 3+ Corner.
Rule vertex_rule(float vertex_sharpness, const float* edge_sharpness, int edge_count);

// Mean of the parent sharpnesses (vertex and incident edges) that become smooth in the
// child, clamped to 1; 0 when none does (ComputeFractionalWeightAtVertex).
float fractional_weight(float parent_vertex, float child_vertex, const float* parent_edges,
                        const float* child_edges, int edge_count);

}  // namespace slv::algo::subdiv
