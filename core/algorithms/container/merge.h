// Merging instanced pieces into one mesh: what every container node (subdivision,
// offset, dual, mirror) does with its `instance` children before its own work.
//
// Each piece is a polygon soup in its own frame plus the instance transform that
// brings it into the container's frame. merge_pieces transforms the positions,
// reverses the facets of pieces whose transform mirrors (negative determinant, so the
// merged surface stays consistently oriented), welds vertices closer than the merge
// epsilon (default_weld_epsilon below, spec 11.3) with a spatial hash grid, and builds the mesh through qe::build_mesh. Sharp edges, corner
// flags and vertex sharpness survive the welding. Unmatched edges are boundary edges:
// the result says how many and which facets of which instance they come from.
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "quadedge/builder.h"
#include "quadedge/mesh.h"

namespace slv::algo {

struct MergePiece {
  const qe::PolygonSoup* soup = nullptr;  // not owned; positions, facets, attributes, edge tags
  glm::dmat4 transform{1.0};
  std::string origin;  // the instance path, for reports ("cube/side3")
};

struct BoundarySource {
  std::string origin;            // the piece
  size_t edges = 0;              // boundary edges on its facets
  std::vector<uint32_t> facets;  // the piece's own facet indices
};

struct MergeResult {
  double epsilon = 0.0;            // the weld distance used
  size_t input_vertices = 0;       // over all pieces
  size_t welded_vertices = 0;      // vertices after welding (before bow-tie splits)
  qe::PolygonSoup soup;            // the merged soup that was built
  qe::BuildReport build;           // its build report (boundary edges, repairs)
  std::vector<uint32_t> piece_vertex_start;  // piece p's vertex i is input vertex start[p] + i
  std::vector<uint32_t> vertex_of;           // input vertex -> merged soup vertex
  std::vector<uint32_t> facet_piece, facet_local;  // merged soup facet -> piece, its facet there
  std::vector<BoundarySource> boundary;      // pieces with boundary edges, in piece order

  size_t boundary_edges() const { return build.boundary_edges; }
  // "4 boundary edges: square#5 facets 0" plus the build report's other repairs; "" when clean.
  std::string summary() const;
};

// The default weld distance (spec 11.3, decided 2026-12-21): 1e-4 of the diagonal of
// the merged bounding box, but at most 4e-4 of the smallest piece's own diagonal (a
// piece with facets, as placed). Copies that SLIDE users make by rotating parts with
// constants typed to three or four digits (1.732 for sqrt 3, 0.866 for its half: a
// relative error of 3e-5) miss each other by that error times their distance from the
// centre of rotation, well under 1e-4 of the scene; vertices a thousandth of a part's
// size apart are more than twice the cap apart, so they stay distinct. 0 when there
// is nothing to weld.
double default_weld_epsilon(double merged_diagonal, double smallest_piece_diagonal);

// mergeepsilon <= 0 selects the default. A piece with a null soup is skipped.
MergeResult merge_pieces(const std::vector<MergePiece>& pieces, double mergeepsilon, qe::Mesh& out);

// Geometry-only update: the pieces have the same topology as when `result` was made
// (only positions or transforms changed). Writes the new positions into `mesh` (and
// result.soup) without welding or building again. Welded vertices take the position
// of the first input vertex welded into them.
void update_merged_positions(const std::vector<MergePiece>& pieces, MergeResult& result, qe::Mesh& mesh);

}  // namespace slv::algo
