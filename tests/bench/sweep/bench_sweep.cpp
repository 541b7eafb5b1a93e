// The sweep at 10^5 path samples and a 32-gon section (3.2M vertices): the topology
// build (Sweeper::rebuild: frames, positions, the quad-edge build), the twist slider
// (Sweeper::update with a new twist: positions only, frames kept; target: well within
// a 60 Hz frame, 16.7 ms), and an update after the path moved (frames recomputed).
// Open helix with caps and closed torus knot; one and two threads for the updates.
//
//   bench_sweep [--quick]      (--quick: 10^4 samples, for a smoke run)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numbers>
#include <vector>

#include "algorithms/sweep/sweep.h"
#include "util/parallel.h"

namespace {

using glm::dvec3;
using slv::algo::SweepInput;
using slv::algo::SweepOptions;
using slv::algo::Sweeper;

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

// Thread CPU time: far less disturbed by the other tenants of a shared machine than
// wall time (for the one-thread runs; two threads are measured in wall time).
double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * double(ts.tv_sec) + 1e-6 * double(ts.tv_nsec);
}

struct Times {
  double median = 0, best = 0, cpu_best = 0;  // wall median and best, CPU best (ms)
};

template <class F>
Times measure(int runs, F&& f) {
  std::vector<double> t;
  double cpu_best = 1e30;
  for (int i = 0; i < runs; ++i) {
    const double s = now_ms(), c = cpu_ms();
    f(i);
    cpu_best = std::min(cpu_best, cpu_ms() - c);
    t.push_back(now_ms() - s);
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.front(), cpu_best};
}

std::vector<dvec3> helix(size_t n, double turns) {
  std::vector<dvec3> p(n);
  for (size_t i = 0; i < n; ++i) {
    const double u = 2 * std::numbers::pi * turns * double(i) / double(n - 1);
    p[i] = {std::cos(u), std::sin(u), 0.05 * u};
  }
  return p;
}

// A (3, 7) torus knot, closed (R = 2, r = 0.8).
std::vector<dvec3> torus_knot(size_t n) {
  std::vector<dvec3> p(n);
  for (size_t i = 0; i < n; ++i) {
    const double u = 2 * std::numbers::pi * double(i) / double(n);
    const double r = 2 + 0.8 * std::cos(7 * u);
    p[i] = {r * std::cos(3 * u), r * std::sin(3 * u), 0.8 * std::sin(7 * u)};
  }
  return p;
}

void run(const char* label, const std::vector<dvec3>& path, bool closed, int build_runs, int update_runs) {
  const slv::algo::CrossSection cs = slv::algo::circle_cross_section(0.03, 32);
  SweepInput in;
  in.path = path;
  in.closed_path = closed;
  in.set_section(cs);
  SweepOptions o;
  o.begin_cap = o.end_cap = !closed;
  Sweeper s;
  slv::util::second_thread_allowed() = true;
  const Times build = measure(build_runs, [&](int) { s.rebuild(in, o); });
  std::printf("%s: %zu samples x 32 = %zu vertices, %zu facets%s\n", label, path.size(), s.mesh().vertex_count(),
              s.mesh().facet_count(), closed ? " (closed)" : " (open, capped)");
  std::printf("  %-28s %9s %9s %9s\n", "ms", "median", "best", "cpu best");
  std::printf("  %-28s %9.1f %9.1f %9.1f\n", "rebuild (topology+positions)", build.median, build.best, build.cpu_best);
  std::vector<dvec3> moved = path;
  for (bool two : {false, true}) {
    slv::util::second_thread_allowed() = two;
    const Times twist = measure(update_runs, [&](int i) {
      o.twist = (closed ? 360.0 : 7.0) * (i % 2 ? 1 : 2);
      s.update(in, o);
    });
    const Times mv = measure(update_runs, [&](int i) {
      for (size_t k = 0; k < moved.size(); ++k) moved[k] = path[k] * (1.0 + 1e-3 * (i % 3 + 1));
      in.path = moved;
      s.update(in, o);
    });
    in.path = path;
    s.update(in, o);
    const char* th = two ? "2 threads" : "1 thread";
    std::printf("  twist update, %-15s %9.2f %9.2f %9.2f   60 Hz (median): %s\n", th, twist.median, twist.best,
                two ? 0.0 : twist.cpu_best, twist.median < 16.7 ? "yes" : "no");
    std::printf("  moved path,   %-15s %9.2f %9.2f %9.2f   60 Hz (median): %s\n", th, mv.median, mv.best,
                two ? 0.0 : mv.cpu_best, mv.median < 16.7 ? "yes" : "no");
  }
  std::printf("  stats: %llu topology builds, %llu geometry updates, %llu frame computations\n",
              (unsigned long long)s.stats().topology_builds, (unsigned long long)s.stats().geometry_updates,
              (unsigned long long)s.stats().frame_computations);
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const size_t n = quick ? 10000 : 100000;
  run("helix", helix(n, 50), false, 3, 21);
  run("torus knot", torus_knot(n), true, 3, 21);
  return 0;
}
