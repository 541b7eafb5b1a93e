// generalface: a planar face bounded by an outer contour and holes (seed "generalface").
//
//   triangulate_general_face  the constrained Delaunay triangulation (CDT) of the face,
//                             by the seed's y-monotone algorithm (type -1) or, for a
//                             terrain Delaunay type, by Delaunay + constraint insertion
//   segment_voronoi           the generalized Voronoi diagram of the contours (sites:
//                             contour vertices and open segments), inside the face
//   offset_contours           Euclidean offsets traced cell by cell from that diagram
//   voronoi_cones             the graphics-hardware picture (cones and tents)
//
// The diagram is a plain value: the scene layer keeps it and calls offset_contours
// again when only offsetmin / offsetmax / offsets change (stats count both).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geom/predicates.h"
#include "quadedge/mesh.h"

namespace slv::algo {

inline constexpr int kGeneralFaceYMonotone = -1;  // GeneralFaceInput::type

struct GeneralFaceInput {
  std::vector<glm::dvec3> outer;                  // the outer contour
  std::vector<std::vector<glm::dvec3>> contours;  // holes (islands by nesting depth)
  int type = kGeneralFaceYMonotone;  // -1 = y-monotone sweep; 0..5 = SLF Delaunay types
  geom::Accuracy accuracy = geom::Accuracy::Float;
  bool randomize = false;            // shuffle the insertion order (terrain types)
  double plane_tolerance = 1e-9;     // relative to the bounding-box diagonal
};

struct GeneralFaceStats {
  size_t vertices = 0, triangles = 0, constrained_edges = 0;
  size_t monotone_pieces = 0;  // y-monotone path: number of monotone polygons
  size_t flips = 0;            // Lawson flips that made the triangulation Delaunay
  size_t removed_points = 0;   // duplicate points and zero-area spikes removed
  size_t reversed_contours = 0;
  double area = 0;             // of the triangles, in the plane of the face
  double ms = 0;               // in all; split into the three phases below
  double prepare_ms = 0, triangulate_ms = 0, mesh_ms = 0;
  std::string algorithm;       // "y-monotone" or "delaunay+insertion"
};

struct GeneralFaceResult {
  std::vector<std::string> warnings, errors;  // errors: no triangulation was made
  GeneralFaceStats stats;
  bool ok() const { return errors.empty(); }
};

// Fills `out` (cleared first) with the triangles of the face; the boundary loops are
// hole faces. Vertices keep their input 3D positions. On error `out` is left empty.
GeneralFaceResult triangulate_general_face(const GeneralFaceInput& in, qe::Mesh& out);

// ---- generalized Voronoi diagram --------------------------------------------------------

// A site: a contour vertex or an open contour segment (from vertex a to vertex b).
struct VoronoiSite {
  bool is_segment = false;
  glm::dvec2 a{0}, b{0};  // a point site uses a only
  int contour = 0, index = 0;  // contour (0 = outer) and vertex / segment index in it
  bool reflex = false;         // point sites: interior angle > 180 degrees
};

// One Voronoi edge inside the face, as two half-edges (h and h ^ 1). Half-edge h bounds
// the cell of site[h]: it runs from vertex[h] to vertex[h ^ 1] with that cell on its left.
struct SegmentVoronoi {
  std::vector<glm::dvec2> vertex_pos;  // Voronoi vertices (inside or on the boundary)
  std::vector<double> vertex_radius;   // distance to the nearest sites
  std::vector<VoronoiSite> sites;
  std::vector<uint32_t> he_site, he_from;  // per half-edge: its cell's site, origin vertex
  std::vector<uint8_t> edge_curved;        // per edge: a parabolic arc (point vs segment)
  std::vector<uint8_t> edge_secondary;     // per edge: a segment endpoint's normal
  std::vector<std::vector<glm::dvec2>> edge_polyline;  // per edge, from he 2e's origin
  std::vector<std::vector<uint32_t>> cell_half_edges;  // per site
  double tolerance = 0;     // chord tolerance of the polylines
  double quantum = 0;       // input grid step (coordinates are snapped to it)
  glm::dvec3 origin{0}, axis_u{1, 0, 0}, axis_v{0, 1, 0};  // plane frame: 3D = o + x u + y v
  std::vector<std::string> warnings, errors;
  double ms = 0;
  size_t edge_count() const { return edge_curved.size(); }
  glm::dvec3 to3d(glm::dvec2 p) const { return origin + p.x * axis_u + p.y * axis_v; }
};

SegmentVoronoi segment_voronoi(const GeneralFaceInput& in, double tol);

// Distance from p to a site (a point, or the closed segment).
double site_distance(const VoronoiSite& s, glm::dvec2 p);

// ---- offsets ------------------------------------------------------------------------------

struct OffsetContour {
  std::vector<glm::dvec2> points;  // a closed loop (last point != first), in plane coords
  bool around_hole = false;        // true: a loop around a hole (clockwise)
};

struct OffsetStats {
  size_t traces = 0;       // offset_contours calls (re-traces from the cached diagram)
  double last_ms = 0;
};

// The level set {p inside : distance(p, contours) = d} as closed loops, d > 0. Pieces are
// line segments parallel to segment sites and circular arcs (sampled within tol) around
// reflex vertices. d <= 0 gives no loops and a warning in *warning (if given).
std::vector<OffsetContour> offset_contours(const SegmentVoronoi& vd, double d, double tol,
                                           std::string* warning = nullptr,
                                           OffsetStats* stats = nullptr);

// Offset distances of the seed's fields: N sets spaced evenly from offsetmin to offsetmax.
std::vector<double> offset_distances(int offsets, double offsetmin, double offsetmax);

// The most offset sets a generalface draws (more are capped by the scene node, with a
// warning): each is traced over the whole diagram, and a thousand lines between two
// distances are already closer than pixels.
inline constexpr int kMaxOffsetSets = 1000;

// The scene layer's cache: the diagram is rebuilt only when the contours, the accuracy
// or the tolerance change; offset sets are re-traced from it (counters show which ran).
class OffsetCache {
 public:
  // The diagram of `in` (rebuilt if the geometry changed since the last call).
  const SegmentVoronoi& diagram(const GeneralFaceInput& in, double tol);
  // The seed's offset sets: offsets N from offsetmin to offsetmax, one list of loops
  // per distance, traced from the cached diagram (call diagram() first).
  std::vector<std::vector<OffsetContour>> offsets(int n, double offsetmin, double offsetmax,
                                                  double tol, std::vector<std::string>* warnings = nullptr);
  size_t diagram_builds() const { return builds_; }
  const OffsetStats& trace_stats() const { return stats_; }

 private:
  bool valid_ = false;
  std::vector<glm::dvec3> outer_;
  std::vector<std::vector<glm::dvec3>> contours_;
  geom::Accuracy acc_ = geom::Accuracy::Float;
  double tol_ = 0;
  SegmentVoronoi vd_;
  size_t builds_ = 0;
  OffsetStats stats_;
};

// ---- cones ---------------------------------------------------------------------------------

// Per-site cones (vertices) and tents (segments) sloping away from the face's plane at
// 45 degrees, coloured per site: seen along the plane's normal with a depth test that
// keeps the surface nearest the viewer, each pixel shows its nearest site.
struct ConeGeometry {
  std::vector<glm::vec3> positions;   // scene coordinates: to3d(p) - distance * normal
  std::vector<glm::vec3> colors;      // per position
  std::vector<uint32_t> triangles;    // 3 indices each
};
ConeGeometry voronoi_cones(const SegmentVoronoi& vd, double radius, int cone_sides = 32);

}  // namespace slv::algo
