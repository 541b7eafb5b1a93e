// triangulate_general_face: prepare the contours, triangulate, make it constrained
// Delaunay, hand back a quad-edge mesh.
#include "algorithms/generalface/generalface.h"

#include <chrono>
#include <cmath>

#include "algorithms/generalface/insertion_cdt.h"
#include "algorithms/generalface/monotone.h"
#include "algorithms/generalface/planar_face.h"
#include "algorithms/generalface/tri2.h"

namespace slv::algo {

GeneralFaceResult triangulate_general_face(const GeneralFaceInput& in, qe::Mesh& out) {
  const auto t0 = std::chrono::steady_clock::now();
  GeneralFaceResult r;
  out.clear();
  if (in.type < -1 || in.type > 5) {
    r.errors.push_back("generalface: type " + std::to_string(in.type) +
                       " is not a Delaunay type (0..5) or -1 (y-monotone)");
    return r;
  }
  const bool monotone = in.type == kGeneralFaceYMonotone;
  gf::PlanarFace face;
  gf::PrepareOptions opt;
  // The insertion path welds coincident points, so contours may touch at a vertex there.
  opt.allow_shared_vertices = true;
  if (!gf::prepare_face(in, opt, face, r.warnings, r.errors)) return r;
  auto since = [](auto t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  };
  r.stats.prepare_ms = since(t0);
  const auto t1 = std::chrono::steady_clock::now();

  gf::Tri2 tri;
  std::vector<std::array<uint32_t, 2>> constraints;
  constraints.reserve(face.size());
  for (uint32_t i = 0; i < face.size(); ++i) constraints.push_back({i, face.next(i)});

  // The monotone path triangulates the face's own points; the insertion path may weld
  // coincident points and fills its own arrays. No copies of 100k-point arrays.
  std::vector<glm::dvec2> ins_pts;
  std::vector<glm::dvec3> ins_pts3;
  const std::vector<glm::dvec2>* P = &face.pts;
  const std::vector<glm::dvec3>* P3 = &face.pts3;
  bool use_monotone = monotone;
  if (monotone && face.shared_vertices) {
    // The sweep needs every vertex on exactly two edges; a vertex shared by two
    // contours has four. The insertion path handles it (same CDT).
    r.warnings.push_back("generalface: contours touch at a vertex; triangulated by constraint "
                         "insertion instead of the y-monotone sweep (same result)");
    use_monotone = false;
  }
  if (use_monotone) {
    r.stats.algorithm = "y-monotone";
    const gf::MonotoneStats ms = gf::triangulate_monotone(face, tri);
    r.stats.monotone_pieces = ms.pieces;
    // A triangulation of n vertices has n - 2 triangles per region contour at even
    // nesting depth and + 2 per hole: anything else means the sweep met input it
    // cannot handle (e.g. naive arithmetic on near-degenerate points).
    long expect = static_cast<long>(face.size());
    for (int d : face.depth) expect += d % 2 ? 2 : -2;
    tri.build_adjacency(face.size());
    const size_t missing = tri.mark_constraints(face.size(), constraints);
    if (missing || static_cast<long>(tri.size()) != expect) {
      r.warnings.push_back("generalface: the y-monotone sweep gave an inconsistent triangulation (" +
                           std::to_string(tri.size()) + " triangles, " + std::to_string(expect) +
                           " expected); triangulated by constraint insertion instead");
      use_monotone = false;
      tri = gf::Tri2{};
    } else {
      bool converged = true;
      r.stats.flips = tri.make_delaunay(face.pts, in.accuracy, &converged);
      if (!converged)
        r.warnings.push_back("generalface: Lawson flips did not converge with naive arithmetic; "
                             "the triangulation may not be Delaunay (use accuracy SLF_FLOAT)");
    }
  }
  if (!use_monotone) {
    r.stats.algorithm = "delaunay+insertion";
    gf::InsertionStats is;
    std::string err;
    if (!gf::triangulate_by_insertion(face, in.type, in.randomize, tri, ins_pts, ins_pts3, constraints, is, &err)) {
      r.errors.push_back("generalface: " + err);
      return r;
    }
    r.stats.flips = is.flips;
    r.stats.algorithm += " (" + is.start + ")";
    if (!is.note.empty()) r.warnings.push_back("generalface: " + is.note);
    P = &ins_pts;
    P3 = &ins_pts3;
  }
  const std::vector<glm::dvec2>& pts = *P;
  r.stats.triangulate_ms = since(t1);
  const auto t2 = std::chrono::steady_clock::now();
  gf::tri2_to_mesh(tri, pts, *P3, out);
  r.stats.mesh_ms = since(t2);

  r.stats.vertices = pts.size();
  r.stats.triangles = tri.size();
  r.stats.constrained_edges = constraints.size();
  r.stats.removed_points = face.removed_points;
  r.stats.reversed_contours = face.reversed;
  double area = 0;
  for (const auto& t : tri.v) {
    const glm::dvec2 a = pts[t[0]], b = pts[t[1]], c = pts[t[2]];
    area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  r.stats.area = area;
  r.stats.ms = since(t0);
  return r;
}

}  // namespace slv::algo
