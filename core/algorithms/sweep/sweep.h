// The sweep node's algorithm: a 2D cross-section swept along a sampled 3D path into a
// tube (closed section) or a ribbon (open section), as a quad-edge mesh
// (spec/slide-language.md 3.18). No scene code: the node samples the curve (the curves
// library), interpolates the controlpoints' scale and rotation per sample, and calls
// this library.
//
// Frames. Every path sample i gets a unit, right-handed frame (t, n, b), n x b = t; a
// section point (x, y) is placed at
//     p_i + x' n_i + y' b_i,   (x', y') = R(theta_i) * (sx_i x, sy_i y)
// i.e. scaled in the section's own axes first, then rotated counter-clockwise (from n
// towards b) by theta_i = azimuth + rotation_i + (twist + closing correction) * s_i / L
// (s_i the arc length at sample i, L the path length, closing segment included on a
// closed path; by sample index when L = 0).
//  - minimize_torsion: rotation-minimising frames by the double reflection method of
//    W. Wang, B. Juettler, D. Zheng and Y. Liu, "Computation of rotation minimizing
//    frames", ACM Transactions on Graphics 27(1), article 2, 2008. The first frame is
//    the Frenet-like frame of the first sample (below), so both modes start alike.
//  - otherwise Frenet-like frames: n is the component of the tangent's change
//    (t_{i+1} - t_{i-1}) normal to t_i; where that vanishes (straight stretches,
//    inflections, a straight path) the neighbouring frame is carried over by the same
//    double reflection, so the frame never jumps for lack of curvature. A straight path
//    starts with n = the world axis least aligned with t, projected (ties: x, y, z).
//    Frenet frames flip by 180 degrees at a true inflection: that is Frenet's nature.
//  - Tangents: given per sample (the curve's derivative: exact, preferred), or else
//    estimated from the samples (Bessel: the derivative of the parabola through a
//    sample and its two neighbours, by chord length; the same parabola at the ends).
//
// Closed path. The rings are the samples (the first is not repeated at the end); a
// last strip joins the last ring to the first. With minimize_torsion, the frame carried
// from the last sample round to the first misses the first frame by an angle phi (the
// RMF's holonomy); the correction -phi is spread along the path by arc length so that
// the tube meets itself without a seam. With `symmetry N` (an N-fold symmetric section
// whose point count is a multiple of N) the correction snaps to the nearest multiple
// of 360/N degrees instead (|correction| <= 180/N), and the last strip joins ring
// vertex j to first-ring vertex j + shift (SweepLayout::closing_shift). The twist of a
// closed path is rounded to the nearest multiple of 360/N as well (any other total
// leaves a seam; a warning says so). SweepResult reports phi, the correction and the
// closing error (how far the ring carried round the loop is from the first ring).
//
// Controlpoints (the node reads them off the path's controls and interpolates them per
// sample). `rotation` is the controlpoint's rz, added to theta above; `tilt` its rx
// and ry: the scaled point (sx x, sy y, 0), in the frame's axes (x along n, y along b,
// z along t), is tilted about x by rx, then about y by ry, then turned about t:
//     Rz(theta) Ry(ry) Rx(rx) (sx x, sy y, 0)
// (a tilt of 90 degrees or more folds the tube back over itself: warned). Key
// sections morph the section: ring i carries key floor(u_i) blended towards key
// floor(u_i) + 1 (mod K, so a closed path blends its last key back into its first) by
// the fraction of u_i = section_at[i]. Every key has the section's point count, so the
// layout is the section's; its orientation (and closedness) decides the facets' sense,
// and a closed key wound the other way is warned about (the tube turns inside out
// where it applies). Caps sit at the area centroid of the section their ring carries.
//
// Orientation. Facets of a closed section whose polygon is counter-clockwise face
// outward; a clockwise section (or a mirroring scale, sx*sy < 0 at the first sample) is
// detected and the facets are reversed, so tubes face outward either way. An open
// section's facets face the right-hand side of its direction (the side that would be
// outside were it a counter-clockwise boundary). `reverse` reverses all (the node's
// `orientation` flag). Caps face away from the tube. The mesh is consistently
// oriented: build_mesh flips nothing.
//
// Topology and geometry. The topology (SweepTopology) depends only on SweepLayout:
// sample and section counts, closedness, caps, mesh type, the orientation (flip) and
// the closing shift. Everything else (path, tangents, scale, rotation, azimuth, twist,
// the section's coordinates) is geometry: Sweeper::update rewrites mesh().position in
// place when the layout is unchanged (a twist slider costs no rebuild), and rebuilds
// and says so (SweepResult::topology_changed) when it changed: new counts, the section
// turned clockwise, or (symmetry > 1 on a closed path) the closing shift moved.
//
// Mesh layout. Vertex (ring i, section point j) is i * section_points + j; the begin
// cap's centre follows the rings, then the end cap's. Side facets: one quad per strip
// and section edge, (i,j) (i,j+1) (i+1,j+1) (i+1,j) (or two triangles (a,b,c) (a,c,d)
// for MeshType::Triangles), reversed when flipped. Caps (open path, closed section
// only): a centre vertex at the section's area centroid and one triangle per section
// edge, in either mesh type (the renderer fans facets from a corner, which a single
// non-convex n-gon, a star, would not survive). Counts: SweepLayout::vertex_count etc.
//
// Preconditions and degenerate input. Nothing throws; problems are reported in the
// SweepResult (like HullResult): `errors` (ok = false, the mesh is emptied) or
// `warnings` (the mesh is still built, consistently oriented, possibly with zero-area
// facets):
//   errors    fewer than 2 path samples or 2 section points; a tangents / scale /
//             rotation / tilt array that is neither empty nor one per sample; key
//             sections that are not whole sections, or without one section_at per
//             sample, or a section_at outside [0, K]; a non-finite coordinate, tangent,
//             scale, rotation, tilt, key point, section_at, azimuth or twist.
//   warnings  repeated path samples (zero-length segments: their rings coincide, the
//             frame is carried over unchanged); a path of zero length (every sample
//             the same point: frames along world axes); a path that reverses (a cusp);
//             a zero given tangent (the estimate is used there); a section of zero
//             size or with repeated consecutive points (zero-length section edges); a
//             closed section of zero area; a zero scale at some samples; a scale that
//             mirrors at some samples but not others (the tube turns inside out); a
//             closed section with 2 points (swept as open); a closed path with 2
//             samples (swept as open); caps asked for where they do not apply (closed
//             path or open section); a cap fan that folds (section not star-shaped
//             about its centroid); symmetry that does not divide the section's point
//             count (ignored) or that the section does not have (a seam: closing error);
//             a closed path's twist rounded to a multiple of 360/N; a tilt of 90
//             degrees or more at some samples; a key section wound the other way.
// Degenerate frames never produce NaN: every normalisation has a fallback.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geom/texture_domain.h"
#include "quadedge/builder.h"
#include "quadedge/mesh.h"

namespace slv::algo {

// The SLF values of the sweep's `meshtype` field (SLF_TRIANGLES, SLF_QUADRILATERALS).
enum class SweepMeshType : int { Triangles = 0, Quadrilaterals = 1 };

// ---- cross-sections ------------------------------------------------------------------

struct CrossSection {
  std::vector<glm::dvec2> points;
  bool closed = false;
  std::vector<std::string> warnings;  // parameters that were adjusted
};

// `slices` points on a circle, counter-clockwise from (radius, 0). slices < 3 is
// raised to 3 (warning); radius 0 gives a zero-size section (the sweep warns).
CrossSection circle_cross_section(double radius, int slices);

// A star of `slices` points: 2*slices vertices alternating outer (at angle 0, 360/slices,
// ...) and inner (half-way between) radius, counter-clockwise. slices < 2 is raised to
// 2 (warning). It has slices-fold symmetry.
CrossSection star_cross_section(double inner_radius, double outer_radius, int slices);

// A polyline profile as it is. It is closed when its last point repeats its first
// (within `close_tolerance`; the repeat is dropped), as a SLIDE polyline closes a
// rectangle: `pointlist (ca cb cc cd ca)`. The 3D overload drops z (a crosssection's
// polyline is written with z = 0).
CrossSection polyline_cross_section(std::span<const glm::dvec2> pts, double close_tolerance = 0);
CrossSection polyline_cross_section(std::span<const glm::dvec3> pts, double close_tolerance = 0);

// ---- frames ----------------------------------------------------------------------------

struct SweepFrame {
  glm::dvec3 t{0, 0, 1}, n{1, 0, 0}, b{0, 1, 0};  // unit, n x b = t
};

struct SweepFrames {
  std::vector<SweepFrame> frames;  // one per sample
  std::vector<double> arc_length;  // per sample, from 0 (chord lengths summed)
  double length = 0;               // closing segment included on a closed path
  // Closed path with minimize_torsion: the angle (degrees, about t_0, counter-clockwise
  // from n_0 towards b_0) of the frame carried from the last sample round to the first,
  // relative to the first frame. 0 otherwise.
  double closing_angle = 0;
  size_t repeated_samples = 0;     // samples at the same place as the previous one
  std::vector<std::string> warnings;
  // Working storage of sweep_frames, kept so that recomputing frames does not allocate.
  struct Scratch {
    std::vector<uint32_t> keys, key_of;
    std::vector<glm::dvec3> key_t, u, t;
    std::vector<double> d;
  } scratch;
};

// The frames of a path (no azimuth, twist or correction applied). `tangents` is empty
// or one per sample (need not be unit). Assumes finite input (Sweeper checks it).
SweepFrames sweep_frames(std::span<const glm::dvec3> path, std::span<const glm::dvec3> tangents,
                         bool closed, bool minimize_torsion);
void sweep_frames(std::span<const glm::dvec3> path, std::span<const glm::dvec3> tangents,
                  bool closed, bool minimize_torsion, SweepFrames& out);  // reuses out's storage

// ---- input, options, result ------------------------------------------------------------

// Views: they must stay valid during the call only.
struct SweepInput {
  std::span<const glm::dvec3> path;      // samples, >= 2
  std::span<const glm::dvec3> tangents;  // empty (estimated) or one per sample
  bool closed_path = false;
  std::span<const glm::dvec2> scale;     // empty (1, 1) or one per sample
  std::span<const double> rotation;      // degrees; empty (0) or one per sample
  std::span<const glm::dvec2> tilt;      // degrees (rx, ry); empty (0) or one per sample
  std::span<const glm::dvec2> section;   // >= 2 points
  bool closed_section = false;
  // Key sections (see "Controlpoints"): K sections of section.size() points each, back
  // to back, and per sample u in [0, K]; empty: `section` at every ring.
  std::span<const glm::dvec2> section_keys;
  std::span<const double> section_at;

  void set_section(const CrossSection& cs) {
    section = cs.points;
    closed_section = cs.closed;
  }
};

struct SweepOptions {
  bool minimize_torsion = true;
  double azimuth = 0;   // degrees: the section's initial rotation about the tangent
  double twist = 0;     // degrees: extra rotation over the whole path, by arc length
  int symmetry = 1;     // closed path: the correction snaps to multiples of 360/symmetry
  bool begin_cap = false, end_cap = false;  // open path and closed section only
  SweepMeshType mesh_type = SweepMeshType::Quadrilaterals;
  bool reverse = false;  // reverse every facet
  geom::TextureDomain texture;  // where the (u, v) domain goes (SweepTopology); a rebuild
};

struct SweepResult {
  bool ok = true;  // false: see errors; the mesh is empty
  std::vector<std::string> warnings;
  std::vector<std::string> errors;
  bool topology_changed = false;  // this call built the topology (or emptied the mesh)
  // Closed path: phi (SweepFrames::closing_angle), the correction spread along the path
  // (degrees), the twist applied (rounded to a multiple of 360/N), and the closing
  // error: the largest distance between a vertex of the ring carried round the loop
  // and its first-ring vertex (0 up to rounding when there is no seam).
  double closing_angle = 0;
  double closing_correction = 0;
  double twist_applied = 0;  // open path: the twist as given
  double closing_error = 0;
  double seconds = 0;
};

// ---- topology --------------------------------------------------------------------------

struct SweepLayout {
  uint32_t samples = 0, section_points = 0;
  bool closed_path = false, closed_section = false;
  bool begin_cap = false, end_cap = false;  // effective (open path, closed section)
  SweepMeshType mesh_type = SweepMeshType::Quadrilaterals;
  bool flip = false;           // facets reversed (clockwise section, mirroring scale, reverse)
  uint32_t closing_shift = 0;  // closed path: last ring vertex j joins first-ring j + shift

  bool operator==(const SweepLayout&) const = default;
  uint32_t strips() const { return closed_path ? samples : samples - 1; }
  uint32_t section_edges() const { return closed_section ? section_points : section_points - 1; }
  uint32_t caps() const { return uint32_t(begin_cap) + uint32_t(end_cap); }
  size_t ring_vertices() const { return size_t(samples) * section_points; }
  size_t vertex_count() const { return ring_vertices() + caps(); }
  size_t edge_count() const;
  size_t facet_count() const;
  uint32_t begin_cap_vertex() const { return uint32_t(ring_vertices()); }
  uint32_t end_cap_vertex() const { return uint32_t(ring_vertices()) + (begin_cap ? 1 : 0); }
};

// The facets of a layout, built once; positions are written separately.
class SweepTopology {
 public:
  SweepTopology() = default;
  // Texture coordinates: u round the section (0 at its first point, 1 back at it or at
  // its last), v along the path (0 at the first sample, 1 at the last or back at the
  // first), through `texture`.
  explicit SweepTopology(const SweepLayout& layout, const geom::TextureDomain& texture = {});

  const SweepLayout& layout() const { return layout_; }
  bool empty() const { return layout_.samples == 0; }
  // Facets (soup vertex indices as in "Mesh layout" above); positions sized, zero.
  const qe::PolygonSoup& soup() const { return soup_; }
  // Replaces `out` with the mesh of the soup at `positions` (resized to vertex_count();
  // swapped into the soup for the build and back, so not copied).
  qe::BuildReport build(std::vector<glm::dvec3>& positions, qe::Mesh& out);

 private:
  SweepLayout layout_;
  qe::PolygonSoup soup_;
};

// The layout and positions of a sweep without building a mesh: validates, computes the
// frames, and writes positions (resized to layout.vertex_count()). On error (ok false)
// `layout` is default and `positions` empty.
SweepResult sweep_geometry(const SweepInput& in, const SweepOptions& o, SweepLayout& layout,
                           std::vector<glm::dvec3>& positions);

// ---- the incremental sweeper -------------------------------------------------------------

class Sweeper {
 public:
  struct Stats {
    uint64_t topology_builds = 0;   // meshes built
    uint64_t geometry_updates = 0;  // position-only updates
    uint64_t frame_computations = 0;  // frames recomputed (path, tangents or mode changed)
  };

  // Builds topology and positions.
  SweepResult rebuild(const SweepInput& in, const SweepOptions& o);
  // Same layout: rewrites mesh().position in place (the topology is left alone); a
  // different layout rebuilds (topology_changed). Frames are recomputed only when the
  // path, the tangents, closedness or minimize_torsion changed.
  SweepResult update(const SweepInput& in, const SweepOptions& o);

  const qe::Mesh& mesh() const { return mesh_; }
  // Attributes a caller adds (facet surfaces) stay until the next rebuild: update()
  // writes positions only.
  qe::Mesh& mesh() { return mesh_; }
  const SweepTopology& topology() const { return topo_; }
  const SweepFrames& frames() const { return frames_; }  // of the last evaluation
  const qe::BuildReport& build_report() const { return report_; }
  const Stats& stats() const { return stats_; }

 private:
  SweepResult evaluate(const SweepInput& in, const SweepOptions& o, bool force_topology);

  SweepTopology topo_;
  qe::Mesh mesh_;
  qe::BuildReport report_;
  SweepFrames frames_;
  bool frames_valid_ = false;
  bool frames_closed_ = false, frames_rmf_ = true;
  std::vector<glm::dvec3> frames_path_, frames_tangents_;  // what frames_ were made from
  std::vector<glm::dvec3> scratch_;
  Stats stats_;
};

// One-shot: replaces `out` with the sweep.
SweepResult sweep(const SweepInput& in, const SweepOptions& o, qe::Mesh& out);

}  // namespace slv::algo
