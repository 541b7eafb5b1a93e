// Which control facet each refined facet descends from, so that a refined facet draws
// in the surface of its control facet at every level (spec 11.5: a facet's own surface
// is the innermost explicit value and beats the container's; issue 18: the inner R/G/B
// surfaces of CS284/G2_3666quads.slf must not give way to the outer one at level 1).
//
// The rule (docs/nodes-subdivision.md, "Surfaces of the refined facets"):
//  - a child made inside one parent face (every child of the primal splits, a
//    Doo-Sabin face face) has the parent's origin;
//  - sqrt(3): each parent triangle keeps the three children at its corners (the
//    triangle at the vertex where its walk of an edge begins), so every facet keeps
//    exactly 3 children per level and no region grows or shrinks with the level;
//  - a Doo-Sabin edge or vertex face, made across several parent faces: a parent
//    "across" a seam (kAcross: it straddles two control facets' regions) does not
//    decide where a "pure" parent is beside it, since the child then lies on the pure
//    parent's side; so the child takes the one facet of its pure parents, and only a
//    child between pure parents of different facets, or among across parents only, is
//    itself across and takes the lowest-numbered facet. The control facets are
//    numbered in merge order: a seam goes to the piece listed first. (Taking the
//    lowest-numbered facet everywhere would let a seam band eat a band of the
//    higher-numbered facet's region at every level, until it vanished.)
// Levels track origins only when some control facet has a surface (Level::face_origin).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "algorithms/subdivision/level.h"
#include "algorithms/subdivision/primal_scheme.h"

namespace slv::algo::subdiv {

// Whether the control mesh's facets carry surfaces worth tracking (any is not -1).
bool has_face_surfaces(const std::vector<int32_t>& face_surface);

// The origins of the children of a primal split of `parent` in the split's numbering
// (refine_primal.cpp: quads, one per parent corner; triangles, 4 per parent face).
// Empty when the parent tracks none.
void primal_child_origins(const Level& parent, Split split, std::vector<uint32_t>& out);

// An origin is a control facet, with this bit set when the face lies across a seam
// between two control facets' regions.
inline constexpr uint32_t kAcross = 0x80000000u;
inline uint32_t facet_of(uint32_t origin) { return origin & ~kAcross; }

// The origin of a child made across several parent faces, by the rule above: add()
// each parent's origin, then origin().
class OriginJoin {
 public:
  void add(uint32_t origin) {
    const uint32_t f = facet_of(origin);
    if (origin & kAcross) {
      across_min_ = std::min(across_min_, f);
      return;
    }
    pure_min_ = std::min(pure_min_, f);
    pure_max_ = std::max(pure_max_, f);
    any_pure_ = true;
  }
  uint32_t origin() const {
    if (any_pure_) return pure_min_ == pure_max_ ? pure_min_ : pure_min_ | kAcross;  // one facet, or between
    return across_min_ == kNone ? kNone : across_min_ | kAcross;                     // among across ones
  }

 private:
  static constexpr uint32_t kNone = 0x7fffffffu;
  uint32_t pure_min_ = kNone, pure_max_ = 0, across_min_ = kNone;
  bool any_pure_ = false;
};

// Per face of a level (or mesh written in its face order): the control surface of its
// origin's facet. face_surface is sized to at least origin.size(); entries past it (the hole
// faces the mesh writers add after the facets) are left as they are.
void surfaces_of_origins(const std::vector<uint32_t>& origin, const std::vector<int32_t>& control_surface,
                         std::vector<int32_t>& face_surface);

}  // namespace slv::algo::subdiv
