// generalface benchmarks, run side by side with the peers in one process:
//  1. CDT of a square with 1000 circular holes of 100 vertices (100k constraints):
//     ours (y-monotone; Delaunay + insertion) vs CGAL CDT with bulk insert_constraints.
//  2. Segment Voronoi of ~10k segments: ours (Boost engine + our mapping, filtering,
//     arc sampling) vs Boost.Polygon alone vs CGAL Segment_Delaunay_graph_2.
//  3. Re-offsetting a 1000-vertex polygon from the cached diagram (target < 1 ms).
// Plain timer, best of R repeats. Usage: bench_generalface [repeats]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <malloc.h>
#include <random>
#include <ctime>

#include <boost/polygon/point_data.hpp>
#include <boost/polygon/segment_data.hpp>
#include <boost/polygon/voronoi.hpp>

#include "../../unit/generalface/cgal_oracles.h"
#include "algorithms/generalface/generalface.h"
#include "quadedge/mesh.h"

using glm::dvec2;
using glm::dvec3;
using slv::algo::GeneralFaceInput;

namespace {

// Process CPU time: the machine is shared by many builds, so wall time mostly measures
// the neighbours; CPU time of this single-threaded process is what the code costs.
double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double best_ms(int reps, const std::function<void()>& f) {
  double best = 1e300;
  for (int i = 0; i < reps; ++i) {
    const double t0 = cpu_ms();
    f();
    best = std::min(best, cpu_ms() - t0);
  }
  return best;
}

// A square [0, s]^2 with k x k circular holes of m vertices (clockwise), slightly jittered.
GeneralFaceInput holes_face(int k, int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  GeneralFaceInput in;
  const double s = k;
  in.outer = {dvec3(0, 0, 0), dvec3(s, 0, 0), dvec3(s, s, 0), dvec3(0, s, 0)};
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      std::vector<dvec3> c;
      for (int a = 0; a < m; ++a) {
        const double th = -2 * M_PI * a / m;
        const double r = 0.3 * (1 + 0.05 * u(rng));
        c.emplace_back(i + 0.5 + r * std::cos(th), j + 0.5 + r * std::sin(th), 0);
      }
      in.contours.push_back(std::move(c));
    }
  return in;
}

void flatten(const GeneralFaceInput& in, std::vector<dvec2>& pts, std::vector<std::pair<size_t, size_t>>& edges) {
  for (size_t c = 0; c <= in.contours.size(); ++c) {
    const auto& l = c == 0 ? in.outer : in.contours[c - 1];
    const size_t s = pts.size();
    for (size_t i = 0; i < l.size(); ++i) {
      pts.emplace_back(l[i].x, l[i].y);
      edges.push_back({s + i, s + (i + 1) % l.size()});
    }
  }
}

}  // namespace

// The CDT comparison (ours two ways, CGAL), printed under a label.
static void cdt_bench(int reps, const char* label) {
  const GeneralFaceInput in = holes_face(32, 100, 1);  // 1024 holes
  std::vector<dvec2> pts;
  std::vector<std::pair<size_t, size_t>> edges;
  flatten(in, pts, edges);
  size_t tri_mono = 0, tri_ins = 0, tri_cgal = 0;
  GeneralFaceInput mono = in, ins = in;
  mono.type = -1;
  ins.type = 3;
  slv::algo::GeneralFaceStats sm, si;  // kept so the work cannot be optimised away
  const double t_mono = best_ms(reps, [&] {
    slv::qe::Mesh m;
    sm = slv::algo::triangulate_general_face(mono, m).stats;
    tri_mono = sm.triangles;
  });
  // A scene node keeps its mesh and rebuilds into it (Mesh::clear keeps capacity).
  slv::qe::Mesh kept;
  const double t_mono_kept = best_ms(reps, [&] {
    sm = slv::algo::triangulate_general_face(mono, kept).stats;
    tri_mono = sm.triangles;
  });
  const double t_ins = best_ms(reps, [&] {
    slv::qe::Mesh m;
    si = slv::algo::triangulate_general_face(ins, m).stats;
    tri_ins = si.triangles;
  });
  const double t_cgal = best_ms(reps, [&] { tri_cgal = gft::cgal_cdt(pts, edges, false).inside; });
  std::printf("CDT  %zu constraint segments, %zu holes; %s\n", edges.size(), in.contours.size(), label);
  std::printf("  ours y-monotone         %9.1f ms  (%zu triangles)  ratio CGAL/ours %.2f\n", t_mono, tri_mono, t_cgal / t_mono);
  std::printf("  ours y-monotone, into the node's kept mesh %6.1f ms  ratio CGAL/ours %.2f\n", t_mono_kept, t_cgal / t_mono_kept);
  std::printf("  ours D&C (slv_delaunay) + insertion %9.1f ms  (%zu triangles)  ratio CGAL/ours %.2f\n", t_ins, tri_ins, t_cgal / t_ins);
  std::printf("  CGAL CDT bulk + marking %9.1f ms  (%zu triangles; CGAL's own structure, no conversion)\n", t_cgal, tri_cgal);
}

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::printf("generalface benchmarks (process CPU time, best of %d)\n", reps);

  // ---- 1. CDT, 100k constraints. First with glibc's default allocator, which returns
  // large freed blocks to the kernel, so every run pays first-touch page faults on its
  // fresh arrays (expensive on this VM); then with the allocator told to keep freed
  // memory, the steady state of a long-running viewer re-triangulating a node.
  cdt_bench(reps, "default allocator");
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  cdt_bench(reps, "allocator keeps freed memory (mallopt M_MMAP_THRESHOLD / M_TRIM_THRESHOLD)");

  // ---- 2. segment Voronoi, ~10k segments
  {
    const GeneralFaceInput in = holes_face(10, 100, 2);  // 100 holes of 100 + 4
    std::vector<dvec2> pts;
    std::vector<std::pair<size_t, size_t>> edges;
    flatten(in, pts, edges);
    size_t ours_edges = 0, boost_edges = 0, sdg_vertices = 0;
    const double t_ours = best_ms(reps, [&] { ours_edges = slv::algo::segment_voronoi(in, 1e-4).edge_count(); });
    const double t_boost = best_ms(reps, [&] {
      namespace bp = boost::polygon;
      std::vector<bp::segment_data<int>> segs;
      const double q = std::ldexp(1.0, -20);
      auto ip = [&](dvec2 p) { return bp::point_data<int>(int(std::lround(p.x / q)), int(std::lround(p.y / q))); };
      for (auto& e : edges) segs.emplace_back(ip(pts[e.first]), ip(pts[e.second]));
      bp::voronoi_diagram<double> vd;
      bp::construct_voronoi(segs.begin(), segs.end(), &vd);
      boost_edges = vd.num_edges() / 2;
    });
    const double t_sdg = best_ms(std::min(reps, 2), [&] { sdg_vertices = gft::cgal_sdg_voronoi_vertices(pts, edges).size(); });
    std::printf("Voronoi  %zu segments\n", edges.size());
    std::printf("  ours (Boost + mapping, inside filter, arcs 1e-4)  %8.1f ms  (%zu inside edges)\n", t_ours, ours_edges);
    std::printf("  Boost.Polygon construct_voronoi alone             %8.1f ms  (%zu edges)  ours/Boost %.2f\n", t_boost, boost_edges, t_ours / t_boost);
    std::printf("  CGAL Segment_Delaunay_graph_2 + its Voronoi vertices %5.1f ms  (%zu vertices)  CGAL/ours %.2f\n", t_sdg, sdg_vertices, t_sdg / t_ours);
  }

  // ---- 3. re-offsetting a 1000-vertex polygon from the cached diagram
  {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    GeneralFaceInput in;
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * i / n;
      const double r = 10 * (1 + 0.15 * std::sin(7 * th) + 0.03 * u(rng));
      in.outer.emplace_back(r * std::cos(th), r * std::sin(th), 0);
    }
    const double t_vd = best_ms(reps, [&] { (void)slv::algo::segment_voronoi(in, 1e-3); });
    const auto vd = slv::algo::segment_voronoi(in, 1e-3);
    const auto ds = slv::algo::offset_distances(10, 0.1, 5.0);
    size_t loops = 0, points = 0;
    const double t_all = best_ms(reps * 5, [&] {
      loops = points = 0;
      for (double d : ds) {
        const auto l = slv::algo::offset_contours(vd, d, 1e-3);
        loops += l.size();
        for (auto& x : l) points += x.points.size();
      }
    });
    std::printf("Offsets  1000-vertex polygon, %zu distances from the cached diagram\n", ds.size());
    std::printf("  diagram (once)            %8.2f ms\n", t_vd);
    std::printf("  re-trace per distance     %8.3f ms  (target < 1 ms; %zu loops, %zu points in all)\n", t_all / ds.size(), loops, points);
  }
  return 0;
}
