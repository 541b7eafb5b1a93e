// Kernel benchmark (docs/bench/kernel.md):
//  1. build_mesh from a 1M-facet quad soup (a closed torus, vertices shared by index)
//     against CGAL Surface_mesh built from the same soup, in the same run: time ratio
//     and heap bytes per edge.
//  2. the position-only update of a 1M-vertex mesh: qe::update_positions plus the
//     Tessellator's update (positions, angle-weighted normals, bbox).
// Usage: bench_kernel [n] (an n x n quad torus, default 1000 -> 1M facets) [repeats]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>

#include <malloc.h>

#include "cgal_peer.h"
#include "draw/tessellate.h"
#include "quadedge/builder.h"
#include "quadedge/checks.h"

using namespace slv;

namespace {

double clock_seconds(clockid_t clock) {
  timespec ts;
  clock_gettime(clock, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Best of `repeats` on `clock`. Default: process CPU time (user + system, page faults
// included), because the machine is shared and wall-clock time mostly measures the
// other tenants. CLOCK_MONOTONIC for the tessellation update, which uses two threads on
// large meshes (CPU time would add both threads up).
double seconds(const std::function<void()>& f, int repeats, clockid_t clock = CLOCK_PROCESS_CPUTIME_ID) {
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = clock_seconds(clock);
    f();
    best = std::min(best, clock_seconds(clock) - t0);
  }
  return best;
}

qe::PolygonSoup torus(int n) {
  qe::PolygonSoup s;
  s.positions.reserve(size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / n;
      s.positions.push_back({(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  auto id = [&](int i, int j) { return uint32_t((j % n) * n + (i % n)); };
  s.facet_start.reserve(size_t(n) * n + 1);
  s.facet_vertices.reserve(4 * size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return s;
}

void run_builds(const qe::PolygonSoup& soup, int repeats, const char* label) {
  size_t our_heap = 0, our_edges = 0;
  const double t_ours = seconds([&] {
    const size_t before = bench::heap_in_use();
    qe::Mesh m;
    {
      const qe::BuildReport r = qe::build_mesh(soup, m);
      if (r.boundary_edges || !r.ok()) std::printf("unexpected: %s\n", r.summary().c_str());
    }  // the report (face -> facet map) is not part of the mesh
    our_heap = bench::heap_in_use() - before;
    our_edges = m.edge_count();
  }, repeats);
  bench::CgalPeer peer(soup);
  bench::CgalBuild cg, cg2, cg3;
  const double t_cgal = seconds([&] { cg = peer.build_soup_to_mesh(); }, repeats);
  const double t_cgal_loop = seconds([&] { cg2 = peer.build_add_face_loop(); }, repeats);
  const double t_cgal_attr = seconds([&] { cg3 = peer.build_with_attributes(); }, repeats);
  if (label[0] == 'c') {
    qe::Mesh m;
    qe::build_mesh(soup, m);
    const qe::Topology t = qe::topology(m);
    std::printf("ours: V %zu E %zu F %zu genus %ld, check_mesh %s\n", t.vertices, t.edges, t.facets, t.genus,
                qe::check_mesh(m, 1).empty() ? "ok" : "FAILED");
  }
  if (label[0] == 'c')
    std::printf("cgal: V %zu E %zu F %zu, is_valid %s\n", cg.vertices, cg.edges, cg.faces, cg.valid ? "yes" : "NO");
  std::printf("\n%-44s %10s %14s\n", label, "cpu s", "heap B/edge");
  std::printf("%-44s %10.3f %14.1f\n", "slideview qe::build_mesh", t_ours, double(our_heap) / our_edges);
  std::printf("%-44s %10.3f %14.1f\n", "CGAL polygon_soup_to_polygon_mesh", t_cgal, double(cg.heap_bytes) / cg.edges);
  std::printf("%-44s %10.3f %14.1f\n", "CGAL Surface_mesh add_face loop", t_cgal_loop, double(cg2.heap_bytes) / cg2.edges);
  std::printf("%-44s %10.3f %14.1f\n", "CGAL soup_to_mesh + the same attributes", t_cgal_attr, double(cg3.heap_bytes) / cg3.edges);
  std::printf("ratio CGAL soup_to_mesh / ours: %.2fx time, %.2fx memory\n", t_cgal / t_ours,
              (double(cg.heap_bytes) / cg.edges) / (double(our_heap) / our_edges));
  std::printf("ratio CGAL add_face loop / ours: %.2fx time\n", t_cgal_loop / t_ours);
  std::printf("ratio CGAL with attributes / ours: %.2fx time, %.2fx memory\n", t_cgal_attr / t_ours,
              (double(cg3.heap_bytes) / cg3.edges) / (double(our_heap) / our_edges));

}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::max(3, std::atoi(argv[1])) : 1000;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const qe::PolygonSoup soup = torus(n);
  std::printf("soup: %zu vertices, %zu quads (closed torus), best of %d\n", soup.positions.size(), soup.facet_count(), repeats);

  // ---- 1. build, twice: with glibc's default allocation (big arrays are fresh mmap
  // pages, so page faults are part of the cost: a cold build), then with a warm heap
  // (mallopt: no mmap, no trim; freed memory is reused, as when a node rebuilds).
  run_builds(soup, repeats, "cold: default malloc, fresh pages");
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  run_builds(soup, repeats, "warm: heap reused (mallopt)");

  // ---- 2. position-only update of a 1M-vertex mesh ------------------------------------
  qe::Mesh m;
  const qe::BuildReport report = qe::build_mesh(soup, m);
  qe::PolygonSoup moved = soup;
  draw::MeshBuffers buffers;
  draw::Tessellator tess;
  const double t_tess_build = seconds([&] { tess.build(m, buffers); }, repeats);
  int frame = 0;
  const double t_copy = seconds([&] {
    ++frame;
    for (auto& p : moved.positions) p.z += 1e-3 * frame;
    qe::update_positions(moved, report, m);
  }, repeats);
  const double t_tess = seconds([&] { tess.update_positions(m, buffers); }, repeats);
  const double w_tess = seconds([&] { tess.update_positions(m, buffers); }, repeats, CLOCK_MONOTONIC);
  std::printf("\n%-44s %10s\n", "position-only update (1 frame)", "cpu s");
  std::printf("%-44s %10.4f\n", "soup edit + qe::update_positions", t_copy);
  std::printf("%-44s %10.4f  (wall %.4f s, 2 threads)\n", "Tessellator::update_positions", t_tess, w_tess);
  std::printf("%-44s %10.4f\n", "(Tessellator::build, for comparison)", t_tess_build);
  std::printf("%zu vertices, %zu triangles, geometry_version %llu\n", buffers.positions.size(), buffers.triangles.size() / 3,
              (unsigned long long)buffers.geometry_version);
  return 0;
}
