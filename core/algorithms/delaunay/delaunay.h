// The terrain node's algorithms: the Delaunay triangulation of points in the plane,
// six ways (spec 11.2), on the quad-edge kernel, and what is derived from it (Voronoi
// diagram, CONES/PLANES site surfaces: voronoi.h, site_surfaces.h).
//
// Output mesh: vertex i is input point i (z = 0; a terrain restores its z values, and
// the vertex order is the input order so it can); every facet is a counter-clockwise
// triangle; the outer face is a hole. Duplicate points are merged into the first
// occurrence: the later copies stay as vertices without edges and `representative`
// names the vertex each one was merged into.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "geom/predicates.h"
#include "quadedge/mesh.h"

namespace slv::algo {

// SLF_TERRAIN_DELAUNAY_* values (spec 11.1).
enum class DelaunayType : int {
  Incremental = 0,           // randomized incremental, walking location, bounding triangle
  IncrementalSlow = 1,       // the same with naive (exhaustive) point location
  IncrementalNoBound = 2,    // incremental with a symbolic vertex at infinity
  DivideAndConquer = 3,      // Guibas and Stolfi 1985 (the default)
  DivideAndConquerAlternating = 4,  // Dwyer 1987: alternating vertical/horizontal cuts
  ConvexHull = 5,            // lower hull of the points lifted to z = x^2 + y^2
};

const char* to_string(DelaunayType t);

struct DelaunayStats {
  size_t input_points = 0;
  size_t distinct_points = 0;
  size_t hull_points = 0;        // distinct points on the convex hull boundary
  size_t triangles = 0;
  size_t flips = 0;              // edge swaps (incremental, repair)
  size_t walk_steps = 0;         // point location steps (incremental)
  size_t fallbacks = 0;          // bounding-triangle pocket fill gave up; rebuilt without
  bool two_threads = false;      // divide and conquer built its halves in two threads
  // Over the steps run in two threads (util::second_thread_allowed()): how much longer
  // the second thread's part took than the calling thread's, in thread CPU time (0
  // where shorter), summed. The calling thread's CPU time plus this is the wall time
  // on two idle cores; on a loaded machine the second thread also waits for a core.
  double second_thread_excess_seconds = 0;
  double seconds = 0;
};

struct DelaunayResult {
  bool ok = true;                       // false: error (non-finite input); `out` empty
  std::vector<std::string> warnings;
  std::vector<std::string> errors;
  // FloatNaive only: the algorithm met contradictory predicate signs (a walk that did
  // not end, a flip that inverted a triangle, a location that found no triangle). The
  // result then may not be a triangulation; it is still a consistent quad-edge mesh.
  bool inconsistent = false;
  std::vector<uint32_t> representative; // per input point: the vertex it was merged into
  DelaunayStats stats;
};

// Replaces `out`. `randomize` shuffles the input order first (fixed seed); for the
// incremental types it selects a biased randomized insertion order (BRIO: random
// rounds, each sorted along a Hilbert curve), the fast order; without it points are
// inserted in input order.
DelaunayResult delaunay(const std::vector<glm::dvec2>& pts, DelaunayType type,
                        geom::Accuracy acc, bool randomize, qe::Mesh& out);

struct RepairStats {
  size_t flips = 0;
  size_t ears = 0;       // triangles added where the boundary became concave
  bool rebuilt = false;  // set by the caller when repair_by_flips returned false
  // The connectivity changed (edges flipped or triangles added): re-upload topology.
  bool topology_changed() const { return flips > 0 || ears > 0; }
};

// Moving points: `mesh` is a triangulation from delaunay() and new_pts its points'
// new positions (same count and order). When every triangle keeps its orientation
// (none inverted or degenerate), moves the vertices (x, y; z is kept), closes
// boundary corners that became concave with new triangles (so the mesh covers the
// new convex hull) and restores the Delaunay property by Lawson flips, returning
// true; otherwise returns false and leaves `mesh` unchanged (the caller rebuilds).
bool repair_by_flips(qe::Mesh& mesh, const std::vector<glm::dvec2>& new_pts,
                     geom::Accuracy acc, RepairStats* stats = nullptr);

}  // namespace slv::algo
