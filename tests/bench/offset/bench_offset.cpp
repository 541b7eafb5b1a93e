// The offset node at 100k input facets: topology build, the position-only update (the
// height slider: must fit a 60 Hz frame, 16.7 ms), the update after the input moved
// (e.g. an upstream subdivision changed), and the self-intersection count against
// CGAL's Polygon_mesh_processing::self_intersections on the same triangles.
//
//   bench_offset [--quick]      (--quick: 10k facets, for a smoke run)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <vector>

#include "cgal_peer.h"
#include "algorithms/offset/offset.h"
#include "algorithms/offset/self_intersections.h"
#include "quadedge/builder.h"
#include "quadedge/traverse.h"

namespace {

using slv::algo::OffsetType;
using slv::algo::Offsetter;
namespace qe = slv::qe;

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

template <class F>
double median_ms(int runs, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const double s = now_ms();
    f(i);
    t.push_back(now_ms() - s);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// A closed torus grid (R = 1, r = 0.3) of nu x nv quads.
qe::Mesh torus(int nu, int nv) {
  qe::PolygonSoup s;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      s.positions.push_back({(1 + 0.3 * std::cos(v)) * std::cos(u),
                             (1 + 0.3 * std::cos(v)) * std::sin(u), 0.3 * std::sin(v)});
    }
  auto id = [&](int i, int j) { return uint32_t((j % nv) * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  qe::Mesh m;
  qe::build_mesh(s, m);
  return m;
}

// An open ribbon: a strip of nu x nv quads twisted by half a turn along its length (the
// kind of subdivided surface the Continuum scenes thicken).
qe::Mesh ribbon(int nu, int nv) {
  qe::PolygonSoup s;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double t = double(i) / nu, w = double(j) / nv - 0.5;
      const double a = std::numbers::pi * t;
      s.positions.push_back({4 * t, w * std::cos(a), w * std::sin(a)});
    }
  auto id = [&](int i, int j) { return uint32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  qe::Mesh m;
  qe::build_mesh(s, m);
  return m;
}

const char* name(OffsetType t) {
  return t == OffsetType::Angular ? "angular" : t == OffsetType::Rounded ? "rounded" : "perforated";
}

void bench_input(const char* label, const qe::Mesh& input, double width) {
  std::printf("\n%s: %zu vertices, %zu facets\n", label, input.vertex_count(), input.facet_count());
  std::printf("%-11s %9s %11s %12s %14s %14s %8s\n", "type", "facets", "rebuild ms",
              "height ms", "moved-input ms", "rebuild/height", "60 Hz");
  qe::Mesh moved = input;
  for (OffsetType type : {OffsetType::Angular, OffsetType::Rounded, OffsetType::Perforated}) {
    Offsetter o;
    o.set_auto_check_limit(0);
    const double rebuild = median_ms(3, [&](int) { o.rebuild(input, type, 0.01, width); });
    const double height = median_ms(21, [&](int i) { o.update(input, 0.01 + 1e-4 * i, width); });
    const double move = median_ms(11, [&](int i) {
      for (auto& p : moved.position) p.z += 1e-5 * (i + 1);
      o.update(moved, 0.01, width);
    });
    if (o.stats().topology_builds != 3)
      std::printf("  (unexpected: %llu topology builds)\n",
                  static_cast<unsigned long long>(o.stats().topology_builds));
    std::printf("%-11s %9zu %11.1f %12.2f %14.2f %14.1f %8s\n", name(type),
                o.result().facet_count(), rebuild, height, move, rebuild / height,
                height < 1000.0 / 60 ? "yes" : "NO");
  }
}

// Fan-triangulates a mesh's facets into a soup (for the comparison with CGAL).
qe::PolygonSoup triangles_of(const qe::Mesh& m) {
  qe::PolygonSoup s;
  s.positions = m.position;
  qe::for_each_facet(m, [&](qe::Index f) {
    std::vector<uint32_t> loop;
    for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(f))) loop.push_back(m.org(e));
    for (size_t i = 1; i + 1 < loop.size(); ++i) s.add_facet({loop[0], loop[i], loop[i + 1]});
  });
  return s;
}

void bench_intersections(const qe::Mesh& input, double height) {
  Offsetter o;
  o.set_auto_check_limit(0);
  o.rebuild(input, OffsetType::Angular, height, 0);
  const qe::PolygonSoup tris = triangles_of(o.result());
  qe::Mesh tm;
  qe::build_mesh(tris, tm);
  size_t ours = 0, peer = 0;
  const double t_ours = median_ms(3, [&](int) { ours = slv::algo::count_intersecting_facet_pairs(tm); });
  const double t_peer = median_ms(1, [&](int) {
    peer = cgal_intersecting_triangle_pairs(tris.positions, tris.facet_vertices);
  });
  std::printf("%-9.2f %10zu %10zu %10zu %10.1f %10.1f %8.2f\n", height, tm.facet_count(), ours, peer,
              t_ours, t_peer, t_peer / t_ours);
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const qe::Mesh t = quick ? torus(200, 50) : torus(500, 200);  // 10k or 100k quads
  bench_input("torus (closed), width 0.002", t, 0.002);
  bench_input("twisted ribbon (open), width 0.0003", quick ? ribbon(500, 20) : ribbon(2000, 50),
              0.0003);
  std::printf("\nself-intersections of the torus's angular offset, fan-triangulated:\n");
  std::printf("%-9s %10s %10s %10s %10s %10s %8s\n", "height", "triangles", "ours", "cgal",
              "ours ms", "cgal ms", "ratio");
  bench_intersections(t, 0.01);  // clean
  bench_intersections(t, 3.0);   // h/2 > R + r: both shells become spindle tori
  return 0;
}
