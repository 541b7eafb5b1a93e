// bench_hull [--quick]: our Quickhull vs qhull ("qhull Qt", libqhull_r) and CGAL
// convex_hull_3 (Epick, into a Surface_mesh), 1e6 points in a cube, in a ball and on
// a sphere. Best of a few runs; ratios > 1 mean we are faster.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>

#include "algorithms/hull/hull.h"

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// Best of `reps` runs in thread CPU time: the machine is shared, and CPU time is far
// less disturbed by other processes than wall time (both sides are measured alike).
static double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
static double best_of(int reps, const std::function<void()>& f) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const double t0 = cpu_now();
    f();
    best = std::min(best, cpu_now() - t0);
  }
  return best;
}

static void run(const char* label, const std::vector<glm::dvec3>& pts, int reps) {
  size_t ours_v = 0, qh_v = 0, cg_v = 0;
  const double to = best_of(reps, [&] {
    slv::qe::Mesh m;
    auto r = slv::algo::convex_hull(pts, slv::geom::Accuracy::Float, m);
    ours_v = r.stats.hull_vertices;
  });
  std::vector<coordT> flat(3 * pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    flat[3 * i] = pts[i].x;
    flat[3 * i + 1] = pts[i].y;
    flat[3 * i + 2] = pts[i].z;
  }
  const double tq = best_of(reps, [&] {
    qhT qh_qh;
    qhT* qh = &qh_qh;
    qh_zero(qh, stderr);
    char opts[] = "qhull Qt";
    if (qh_new_qhull(qh, 3, int(pts.size()), flat.data(), False, opts, nullptr, stderr) == 0)
      qh_v = qh->num_vertices;
    qh_freeqhull(qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(qh, &curlong, &totlong);
  });
  std::vector<K::Point_3> q;
  q.reserve(pts.size());
  for (auto& p : pts) q.emplace_back(p.x, p.y, p.z);
  const double tc = best_of(reps, [&] {
    CGAL::Surface_mesh<K::Point_3> sm;
    CGAL::convex_hull_3(q.begin(), q.end(), sm);
    cg_v = sm.number_of_vertices();
  });
  std::printf("%-8s n=%zu  ours %.3f s (%zu vertices)  qhull %.3f s (%zu)  CGAL %.3f s (%zu)  "
              "qhull/ours = %.2f  CGAL/ours = %.2f\n",
              label, pts.size(), to, ours_v, tq, qh_v, tc, cg_v, tq / to, tc / to);
}

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const size_t n = quick ? 100000 : 1000000;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g;
  std::vector<glm::dvec3> cube(n), ball, sphere(n);
  for (auto& p : cube) p = {u(rng), u(rng), u(rng)};
  while (ball.size() < n) {
    glm::dvec3 p{u(rng), u(rng), u(rng)};
    if (p.x * p.x + p.y * p.y + p.z * p.z <= 1) ball.push_back(p);
  }
  for (auto& p : sphere) {
    glm::dvec3 v{g(rng), g(rng), g(rng)};
    p = v / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  }
  run("cube", cube, 3);
  run("ball", ball, 3);
  run("sphere", sphere, quick ? 2 : 1);
  return 0;
}
