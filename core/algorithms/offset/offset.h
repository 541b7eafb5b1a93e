// The offset node's algorithms: a naive offset surface of any polygon mesh (seed,
// "offset"; spec/slide-language.md 11.3, "offset types").
//
//   ANGULAR     a closed slab: the surface moved along its vertex normals by +height/2
//               (top) and -height/2 (bottom); each boundary rim is a wedge whose apex is
//               pushed out by `width` in the tangent plane, two quads per boundary edge.
//   ROUNDED     the same slab with a half-round rim of radius height/2 (kRoundedSegments
//               quads per boundary edge); width does not apply (seed: "width applies
//               for SLF_OFFSET_ANGULAR only").
//   PERFORATED  every facet becomes a frame around a hole inset by `width` (mitred
//               corners), thickened by `height`, hole walls closed: a lattice. A facet
//               too small for its hole stays solid.
//
// The output is always closed and consistently oriented (every edge has two facets),
// built through the quad-edge builder, so the scene can draw and export it.
//
// Incremental use: rebuild() when the type or the input topology changes; update() when
// only positions, height or width change: it rewrites result().position in place and
// leaves the topology alone. The one exception is PERFORATED, where a width change can
// make a facet too small for its hole (or large enough again): that changes the
// topology, so update() rebuilds and says so in stats().topology_builds.
//
// Self-intersections are not resolved (the seed calls the offsets naive) but can be
// counted: the number of facet pairs of the result that intersect other than in their
// shared vertices and edges (uniform-grid broad phase, exact triangle tests).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "algorithms/offset/input_topology.h"
#include "quadedge/builder.h"
#include "quadedge/mesh.h"

namespace slv::algo {

enum class OffsetType { Angular = 0, Rounded = 1, Perforated = 2 };  // SLF_OFFSET_ values

// The SLF value of the `type` field (0, 1, 2) as an OffsetType; false for any other.
inline bool offset_type_from_slf(int value, OffsetType& out) {
  if (value < 0 || value > 2) return false;
  out = static_cast<OffsetType>(value);
  return true;
}

// Segments of the ROUNDED rim's half circle (7 rim vertices between top and bottom):
// at the default view an 8-gon half circle reads as round and costs 8 quads per edge.
inline constexpr int kRoundedSegments = 8;

class Offsetter {
 public:
  struct Stats {
    uint64_t topology_builds = 0;   // rebuilds of the result's topology
    uint64_t geometry_updates = 0;  // position-only updates
    size_t self_intersections = static_cast<size_t>(-1);  // -1: not computed
  };

  // Builds the result's topology and positions. Throws std::invalid_argument when
  // height or width is not finite. Height's sign is ignored; a negative width is 0.
  void rebuild(const qe::Mesh& input, OffsetType type, double height, double width);

  // Same input topology, new positions and/or height/width: rewrites positions only
  // (rebuilds instead if the input's element counts changed, or, for PERFORATED, if a
  // facet's hole appears or disappears).
  void update(const qe::Mesh& input, double height, double width);

  const qe::Mesh& result() const { return result_; }
  const Stats& stats() const { return stats_; }
  OffsetType type() const { return type_; }
  // What the builder repaired in the last topology build (empty for manifold input).
  const qe::BuildReport& build_report() const { return report_; }

  // Counts intersecting facet pairs of the result if it has at most facet_limit facets
  // (pass SIZE_MAX to force); otherwise returns -1. The count is kept in stats().
  size_t count_self_intersections(size_t facet_limit);

  // rebuild() and update() count self-intersections themselves when the result has at
  // most this many facets (default 4096; 0 turns the automatic check off).
  void set_auto_check_limit(size_t facets) { auto_check_limit_ = facets; }

 private:
  void build_topology();
  bool refresh_input(const qe::Mesh& input);  // true if positions changed
  bool classify_holes();                       // true if the hole pattern changed
  void evaluate_positions();
  void auto_check();

  OffsetType type_ = OffsetType::Angular;
  double half_height_ = 0, width_ = 0;
  offset_detail::InputTopology topo_;
  std::vector<glm::dvec3> input_position_;  // the input positions last evaluated
  std::vector<int32_t> face_surface_;       // the input's per-face surface ids
  std::vector<glm::dvec3> vertex_normal_;   // per input vertex, unit
  std::vector<glm::dvec3> normal_scratch_;  // vertex_normals' second-thread sums
  std::vector<glm::dvec3> rim_mitre_;       // per boundary corner: outward, unit width
  std::vector<glm::dvec3> inset_mitre_;     // per facet corner: inward, unit width
  std::vector<uint8_t> corner_ok_;          // per facet corner: inset mitre defined
  std::vector<glm::dvec3> facet_normal_;    // per facet: unit Newell normal
  std::vector<uint8_t> facet_hole_;         // per facet: PERFORATED facet has a hole
  double classified_width_ = -1;            // width facet_hole_ was computed for
  // Output vertex layout (see offset.cpp): [top | bottom | rim | inner top | inner bottom].
  std::vector<uint32_t> out_of_vertex_;     // input vertex -> its top vertex, or kNone
  uint32_t used_vertices_ = 0, rim_base_ = 0, inner_base_ = 0;
  std::vector<uint32_t> inner_of_corner_;   // facet corner -> inner top vertex, or kNone
  qe::Mesh result_;
  qe::BuildReport report_;
  Stats stats_;
  size_t auto_check_limit_ = 4096;
};

}  // namespace slv::algo
