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
//    "across" a seam (kAcross: it straddles control facets' regions) does not decide
//    where a "pure" parent is beside it, since the child then lies on the pure
//    parent's side; so the child takes the one facet of its pure parents. A child
//    between pure parents of different facets lies across a seam itself and takes
//    the lowest-numbered facet: on an edge seam (two facets), or at a corner (three or
//    more: kCorner). A child among across parents only lies on the seam they share:
//    beside a corner and an edge seam, on the edge seam, so it takes the edge seam's
//    origin (else a corner's facet would creep along every seam leaving the corner, one
//    face further at each level); among seams of one kind, the lowest-numbered facet.
//    The control facets are numbered in merge order: a seam goes to the piece listed
//    first. (The lowest-numbered facet for every child made across faces would let a
//    seam band take a band of the higher-numbered facet's region at every level.)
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

// An origin is a control facet, with kAcross set when the face lies across a seam
// between control facets' regions, and kCorner too when that seam is a corner.
inline constexpr uint32_t kAcross = 0x80000000u;
inline constexpr uint32_t kCorner = 0x40000000u;
inline uint32_t facet_of(uint32_t origin) { return origin & ~(kAcross | kCorner); }

// The origin of a child made across several parent faces, by the rule above: add()
// each parent's origin, then origin().
class OriginJoin {
 public:
  void add(uint32_t origin) {
    const uint32_t f = facet_of(origin);
    if (origin & kAcross) {
      const uint32_t kind = origin & kCorner;  // an edge seam (0) wins over a corner
      if (across_ == kNone || kind < across_kind_ || (kind == across_kind_ && f < across_)) {
        across_ = f;
        across_kind_ = kind;
      }
      return;
    }
    if (pure_count_ < 3 && std::find(pure_, pure_ + pure_count_, f) == pure_ + pure_count_) pure_[pure_count_++] = f;
    pure_min_ = std::min(pure_min_, f);
  }
  uint32_t origin() const {
    if (pure_count_ == 1) return pure_min_;
    if (pure_count_ == 2) return pure_min_ | kAcross;
    if (pure_count_ == 3) return pure_min_ | kAcross | kCorner;
    return across_ == kNone ? kNone : across_ | kAcross | across_kind_;
  }

 private:
  static constexpr uint32_t kNone = 0x3fffffffu;
  uint32_t pure_[3] = {0, 0, 0};  // the first three distinct pure facets
  uint32_t pure_count_ = 0, pure_min_ = kNone, across_ = kNone, across_kind_ = 0;
};

// Per face of a level (or mesh written in its face order): the control surface of its
// origin's facet. face_surface is sized to at least origin.size(); entries past it (the hole
// faces the mesh writers add after the facets) are left as they are.
void surfaces_of_origins(const std::vector<uint32_t>& origin, const std::vector<int32_t>& control_surface,
                         std::vector<int32_t>& face_surface);

}  // namespace slv::algo::subdiv
