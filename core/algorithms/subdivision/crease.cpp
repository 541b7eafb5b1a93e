#include "algorithms/subdivision/crease.h"

namespace slv::algo::subdiv {

Rule vertex_rule(float vertex_sharpness, const float* edge_sharpness, int edge_count) {
  if (vertex_sharpness > 0.0f) return Rule::Corner;
  int sharp = 0;
  for (int i = 0; i < edge_count; ++i) sharp += edge_sharpness[i] > 0.0f;
  return sharp == 0 ? Rule::Smooth : sharp == 1 ? Rule::Dart : sharp == 2 ? Rule::Crease : Rule::Corner;
}

float fractional_weight(float parent_vertex, float child_vertex, const float* parent_edges,
                        const float* child_edges, int edge_count) {
  int count = 0;
  float sum = 0.0f;
  if (parent_vertex > 0.0f && child_vertex <= 0.0f) {
    count = 1;
    sum = parent_vertex;
  }
  for (int i = 0; i < edge_count; ++i) {
    if (parent_edges[i] > 0.0f && child_edges[i] <= 0.0f) {
      sum += parent_edges[i];
      ++count;
    }
  }
  if (count == 0) return 0.0f;
  const float w = sum / static_cast<float>(count);
  return w > 1.0f ? 1.0f : w;
}

}  // namespace slv::algo::subdiv
