// The mask rules of one primal scheme over a small neighbourhood (the role of
// OpenSubdiv's Sdc::Scheme): each function writes the weights of one child vertex in
// terms of parent vertices, knowing nothing of how the refiner stores topology beyond
// the parent Level. The refiner (refine_primal.cpp) picks the rule (smooth, crease,
// corner, or a blend of two for semi-sharp features) and calls these.
#pragma once

#include <memory>
#include <vector>

#include "algorithms/subdivision/level.h"
#include "algorithms/subdivision/stencil_table.h"

namespace slv::algo::subdiv {

enum class Split { Quad, Triangle };  // Catmull-Clark's quad split, or the 1-to-4 split

class PrimalScheme {
 public:
  virtual ~PrimalScheme() = default;
  virtual Split split() const = 0;
  // Interpolating schemes keep every parent vertex where it is.
  virtual bool interpolating() const = 0;
  virtual void face_point(const Level&, uint32_t /*f*/, RowWriter&) const {}
  virtual void edge_smooth(const Level&, uint32_t e, RowWriter&) const = 0;
  // Sharp edge: the midpoint for approximating schemes, the 4-point curve rule for
  // interpolating ones.
  virtual void edge_crease(const Level&, uint32_t e, RowWriter&) const = 0;
  virtual void vertex_smooth(const Level&, uint32_t v, RowWriter& w) const { w.add(v, 1.0); }
  // Crease vertex: e0, e1 are its two sharp edges.
  virtual void vertex_crease(const Level&, uint32_t v, uint32_t /*e0*/, uint32_t /*e1*/, RowWriter& w) const {
    w.add(v, 1.0);
  }

  // The fast path for the bulk of a level: a child vertex whose rule is the smooth one
  // on a regular neighbourhood (no sharp vertex or edge around it, every face of the
  // scheme's own kind) is a whole row whose weights depend only on its length, written
  // with RowWriter::fixed_row (kinds kVertexRow, kEdgeRow, kFaceRow). Each writes the
  // rows of vertices (edges, faces) i = from, from + 1, ... while they are regular and
  // i < to, and returns the first i not written (the general rules above take it); the
  // rows are the same either way. One virtual call per run, not per row: schemes with
  // fast rows derive from InlineRunScheme below.
  static constexpr uint32_t kVertexRow = 0, kEdgeRow = 1, kFaceRow = 2;

  // Direct evaluation, for a rebuild (the role of OpenSubdiv's PrimvarRefiner): the
  // points of the child vertices straight from src, where the scheme has a cheaper
  // form than its rows. The rows are expanded so that every row reads only the level
  // above (what an update wants: one pass, no order within a level); evaluated as the
  // masks are stated instead, Catmull-Clark computes the face points first and makes
  // the edge and vertex points from them, which skips reading the faces' corners
  // again for every edge and vertex.
  // Child vertices the direct form does not cover (sharp, boundary, blended rules)
  // are appended to `others`, for the refiner to evaluate through their rows; a scheme
  // without a direct form (direct_form() false, which the refiner asks to plan a
  // rebuild) leaves them all to their rows, so evaluating this way is right for any.
  virtual bool direct_form() const { return false; }
  virtual void evaluate_direct(const Level& p, const glm::dvec3* /*src*/, glm::dvec3* /*dst*/,
                               std::vector<uint32_t>& others) const {
    const uint32_t n = p.vertex_count + (split() == Split::Quad ? p.face_count() : 0) + p.edge_count();
    for (uint32_t r = 0; r < n; ++r) others.push_back(r);
  }

  virtual uint32_t regular_vertices(const Level&, uint32_t from, uint32_t /*to*/, RowWriter&) const { return from; }
  virtual uint32_t regular_edges(const Level&, uint32_t from, uint32_t /*to*/, RowWriter&) const { return from; }
  virtual uint32_t regular_faces(const Level&, uint32_t from, uint32_t /*to*/, RowWriter&) const { return from; }
};

// The run loops over a scheme's own row rules: Rules (the scheme itself, CRTP) has
// static bool vertex_row, edge_row and optionally face_row (Level, index, RowWriter),
// each writing one fixed row or returning false without writing. Calling them through
// the template keeps them inlined in the loop, which is what makes the runs fast.
template <class Rules>
class InlineRunScheme : public PrimalScheme {
 public:
  uint32_t regular_vertices(const Level& p, uint32_t from, uint32_t to, RowWriter& w) const final {
    while (from < to && Rules::vertex_row(p, from, w)) ++from;
    return from;
  }
  uint32_t regular_edges(const Level& p, uint32_t from, uint32_t to, RowWriter& w) const final {
    while (from < to && Rules::edge_row(p, from, w)) ++from;
    return from;
  }
  uint32_t regular_faces(const Level& p, uint32_t from, uint32_t to, RowWriter& w) const final {
    if constexpr (requires { Rules::face_row(p, from, w); })
      while (from < to && Rules::face_row(p, from, w)) ++from;
    return from;
  }
};

std::unique_ptr<PrimalScheme> make_catmull_clark();
std::unique_ptr<PrimalScheme> make_loop();
std::unique_ptr<PrimalScheme> make_linear_triangle();
std::unique_ptr<PrimalScheme> make_butterfly();
std::unique_ptr<PrimalScheme> make_zorin();

// The approximating crease rules shared by Catmull-Clark and Loop: midpoint, and
// 3/4 v + 1/8 (a + b) along the crease.
void crease_midpoint(const Level&, uint32_t e, RowWriter&);
void crease_vertex_cubic(const Level&, uint32_t v, uint32_t e0, uint32_t e1, RowWriter&);
// The interpolating crease rule: the 4-point curve rule -1/16, 9/16, 9/16, -1/16 along
// the crease polygon; past an end that is not a crease vertex the polygon is extended
// by reflection (p0 = 2a - b).
void crease_four_point(const Level&, uint32_t e, RowWriter&);

// One refinement step: child topology from the parent by the scheme's split, and one
// table row per child vertex. Child vertex order: Quad: parent vertices, face points,
// edge points; Triangle: parent vertices, edge points. Parent needs incidence.
void refine_primal(const Level& parent, const PrimalScheme& scheme, Level& child, StencilTable& table);
// Its two halves: the child topology alone (with its incidence, found by place from
// the parent's; the parent needs incidence), and the table rows alone (which need only
// the parent, so the last level's rows are written without building that level).
//
// incidence_lists = false leaves the child's incidence partial (Level::partial_incidence:
// offsets, valences and each vertex's first edge, which is all that evaluating a
// smooth closed level directly and writing its child mesh read); complete_incidence
// (with the same parent) fills in the rest when rows are wanted.
void split_primal(const Level& parent, Split split, Level& child, bool incidence_lists = true);
void complete_incidence(const Level& parent, Split split, Level& child);
// The rows of child vertices [r0, r1) into `table` (its row 0 is child vertex r0).
void primal_rows(const Level& parent, const PrimalScheme& scheme, StencilTable& table, uint32_t r0 = 0,
                 uint32_t r1 = kNoIndex);
// The points of every child vertex into dst from src, by the scheme's direct
// evaluation, the child vertices it leaves through their rows (written into `scratch`,
// which then does not hold the level's table).
void primal_points(const Level& parent, const PrimalScheme& scheme, const glm::dvec3* src, glm::dvec3* dst,
                   StencilTable& scratch);
// The child's vertex count, and a row that splits the rows into two halves of about the
// same work (for two threads).
uint32_t primal_child_vertices(const Level& parent, Split split);
uint32_t primal_middle_row(const Level& parent, Split split);
// The child edge (a half of parent edge e) that ends at parent vertex v: halves 2e
// (from edge_verts[2e]) and 2e + 1 (from edge_verts[2e + 1]), both directed from the
// parent vertex to the edge point. The split and the direct child-mesh writer share it.
inline uint32_t half_at(const Level& p, uint32_t e, uint32_t v) {
  return 2 * e + (p.edge_verts[2 * e] == v ? 0u : 1u);
}
// The same for the edge of corner k: its half at the corner's own vertex, and its half
// at the far end (the next corner's vertex), by Level::corner_layout when it is known.
// enters_corner: whether corner k's edge is directed into the corner's vertex.
inline bool enters_corner(Level::CornerLayout layout, uint32_t k) {
  if (layout == Level::CornerLayout::QuadSplit) return (k & 3) >= 2;
  const uint32_t f = k / 3;
  return (f & 3) == 3 || k - 3 * f == 2;
}
inline uint32_t half_leaving(const Level& p, uint32_t k) {
  const uint32_t e = p.face_edges[k];
  if (p.corner_layout == Level::CornerLayout::Unknown) return half_at(p, e, p.face_verts[k]);
  return 2 * e + (enters_corner(p.corner_layout, k) ? 1u : 0u);
}
inline uint32_t half_entering(const Level& p, uint32_t k, uint32_t next_vertex) {
  const uint32_t e = p.face_edges[k];
  if (p.corner_layout == Level::CornerLayout::Unknown) return half_at(p, e, next_vertex);
  return 2 * e + (enters_corner(p.corner_layout, k) ? 0u : 1u);
}

}  // namespace slv::algo::subdiv
