// bench_delaunay [--quick] [--dc]: side-by-side timings, best of a few runs, with
// ratios (CGAL time / our time: > 1 means we are faster). --quick uses 1e5 points
// only; --dc times only the two divide and conquer types (and CGAL); --warm runs only
// the section where the allocator keeps freed memory. At 1e6 uniform points the
// divide and conquer lines are followed by interleaved ratios (see paired_ratio).
//
// Divide and conquer builds the halves of its top-level cut in two threads (from
// 8192 points on, when util::second_thread_allowed()): its lines give our time with
// one thread (thread CPU time, as every other figure here) and with two (wall time,
// which counts both threads' work only as far as they overlap; only meaningful on an
// otherwise idle machine), each against CGAL's one-thread CPU time from the same run.
// On a loaded machine the second thread waits for a core; the "idle estimate" is the
// calling thread's CPU time plus, for each step run in two threads, how much longer
// the second thread's part took (DelaunayStats::second_thread_excess_seconds): the
// wall time on two free cores.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <malloc.h>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "algorithms/delaunay/delaunay.h"
#include "../interleaved.h"
#include "util/parallel.h"

using namespace slv;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// Best of `reps` runs in thread CPU time: the machine is shared, and CPU time is far
// less disturbed by other processes than wall time (both sides are measured alike).
static double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
static double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
static double best_of(int reps, const std::function<void()>& f, double (*now)() = cpu_now) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const double t0 = now();
    f();
    best = std::min(best, now() - t0);
  }
  return best;
}

static bool g_dc_only = false;

// Interleaved runs of ours and CGAL (interleaved.h); `wall`: both sides in wall time
// (for our two-thread runs; CGAL runs one thread either way). Each of our runs there
// follows a CGAL run, which leaves the heap in a state that slows what follows
// (docs/bench/hull-delaunay.md): these ratios are lower bounds for a process that does
// not also run CGAL.
static bench::PairedRatio paired_ratio(const std::function<void()>& ours, const std::function<void()>& cgal,
                                       int pairs, bool wall) {
  return bench::interleaved_ratio(
      [wall](const std::function<void()>& f) { return best_of(1, f, wall ? wall_now : cpu_now); }, ours, cgal,
      pairs);
}

static bool is_dc(algo::DelaunayType t) {
  return t == algo::DelaunayType::DivideAndConquer ||
         t == algo::DelaunayType::DivideAndConquerAlternating;
}

// pairs > 0: also the paired ratios of the divide and conquer types (1 and 2 threads).
static void run(const char* label, const std::vector<glm::dvec2>& pts, int reps, bool with_slow,
                int pairs = 0) {
  std::vector<K::Point_2> q;
  q.reserve(pts.size());
  for (auto& p : pts) q.emplace_back(p.x, p.y);
  size_t cgal_faces = 0;
  auto cgal = [&] {
    CGAL::Delaunay_triangulation_2<K> dt(q.begin(), q.end());
    cgal_faces = dt.number_of_faces();
  };
  const double tc = best_of(reps, cgal);
  std::printf("%-28s n=%-8zu CGAL DT2 (Epick, range)        %8.3f s  (%zu triangles)\n", label,
              pts.size(), tc, cgal_faces);
  const algo::DelaunayType types[] = {
      algo::DelaunayType::DivideAndConquer, algo::DelaunayType::DivideAndConquerAlternating,
      algo::DelaunayType::Incremental, algo::DelaunayType::IncrementalNoBound,
      algo::DelaunayType::ConvexHull, algo::DelaunayType::IncrementalSlow};
  for (auto t : types) {
    if (t == algo::DelaunayType::IncrementalSlow && !with_slow) continue;
    if (g_dc_only && !is_dc(t)) continue;
    size_t tris = 0;
    algo::DelaunayStats st;
    auto build = [&] {
      qe::Mesh m;
      auto r = algo::delaunay(pts, t, geom::Accuracy::Float, true, m);
      tris = r.stats.triangles;
      st = r.stats;
    };
    if (is_dc(t)) {
      util::second_thread_allowed() = false;
      const double one = best_of(reps, build);
      util::second_thread_allowed() = true;
      // Two threads: wall time, and the idle-machine estimate from thread CPU times.
      double two = 1e30, idle = 1e30;
      for (int r = 0; r < std::max(reps, 3); ++r) {
        const double w0 = wall_now(), c0 = cpu_now();
        build();
        const double c = cpu_now() - c0, w = wall_now() - w0;
        two = std::min(two, w);
        if (st.two_threads) idle = std::min(idle, c + st.second_thread_excess_seconds);
      }
      util::second_thread_allowed() = false;
      char est[64] = "";
      if (idle < 1e30) std::snprintf(est, sizeof est, " [idle estimate %.1f ms, %.2fx]", idle * 1e3, tc / idle);
      std::printf("%-28s n=%-8zu %-32s ours %8.1f ms (1 thread) %8.1f ms (2 threads, wall) | CGAL %8.1f ms"
                  " | ratio %.2fx / %.2fx%s  (%zu triangles)\n",
                  label, pts.size(), algo::to_string(t), one * 1e3, two * 1e3, tc * 1e3, tc / one,
                  tc / two, est, tris);
      if (pairs > 0) {
        const bench::PairedRatio p1 = paired_ratio(build, cgal, pairs, false);
        util::second_thread_allowed() = true;
        const bench::PairedRatio p2 = paired_ratio(build, cgal, pairs, true);
        util::second_thread_allowed() = false;
        std::printf("%-28s %-43s interleaved (%d alternating runs each): ratio of bests %.2fx, of pairs median"
                    " %.2fx (range %.2f-%.2f) with 1 thread; %.2fx, %.2fx (%.2f-%.2f) with 2 threads (wall)\n",
                    "", "", pairs, p1.of_bests, p1.median, p1.lo, p1.hi, p2.of_bests, p2.median, p2.lo, p2.hi);
      }
      continue;
    }
    const double to = best_of(t == algo::DelaunayType::IncrementalSlow ? 1 : reps, build);
    std::printf("%-28s n=%-8zu %-32s %8.3f s  (%zu triangles)  CGAL/ours = %.2f\n", label,
                pts.size(), algo::to_string(t), to, tris, tc / to);
  }
}

static std::vector<glm::dvec2> uniform(size_t n, uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<glm::dvec2> p(n);
  for (auto& v : p) v = {u(rng), u(rng)};
  return p;
}

int main(int argc, char** argv) {
  // One thread everywhere but in the two-thread figures of the D&C lines: the other
  // types (and the moving terrain's rebuilds) also hand the sort's neighbour step and
  // the result's writing to a second thread from 8192 points on, which thread CPU time
  // would not count.
  util::second_thread_allowed() = false;
  bool quick = false, warm_only = false;
  for (int i = 1; i < argc; ++i) {
    quick = quick || std::strcmp(argv[i], "--quick") == 0;
    g_dc_only = g_dc_only || std::strcmp(argv[i], "--dc") == 0;
    warm_only = warm_only || std::strcmp(argv[i], "--warm") == 0;
  }
  if (!warm_only) {
    run("uniform", uniform(10000, 1), 3, true);
    run("uniform", uniform(100000, 2), 3, false);
  }
  if (!quick) {
    std::vector<glm::dvec2> grid;
    for (int y = 0; y < 1000; ++y)
      for (int x = 0; x < 1000; ++x) grid.push_back({double(x), double(y)});
    if (!warm_only) {
      run("uniform", uniform(1000000, 3), 2, false, 5);
      run("grid 1000x1000", grid, 2, false);
    }
    // The same again with the allocator told to keep freed memory, as the viewer runs
    // (app/main/main.cpp): a rebuild then reuses the previous run's pages instead of
    // faulting fresh ones in (first-touch faults are expensive on this VM). Both sides
    // run under the same setting.
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    std::printf("-- allocator keeps freed memory (mallopt M_MMAP_THRESHOLD / M_TRIM_THRESHOLD):\n");
    run("uniform (warm heap)", uniform(1000000, 3), 3, false, 5);
    run("grid 1000x1000 (warm heap)", grid, 3, false);
  }
  if (g_dc_only) return 0;
  // A terrain of 1e4 points moving every frame: repair by flips vs rebuild.
  auto pts = uniform(10000, 4);
  qe::Mesh m;
  algo::delaunay(pts, algo::DelaunayType::DivideAndConquer, geom::Accuracy::Float, false, m);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ang(0, 6.283185307179586);
  std::vector<double> phase(pts.size());
  for (auto& a : phase) a = ang(rng);
  const auto base = pts;
  int frames = 120, repaired = 0;
  size_t flips = 0;
  const double t0 = cpu_now();
  for (int f = 0; f < frames; ++f) {
    // Each point circles its rest position (radius 1e-3 of the domain).
    for (size_t i = 0; i < pts.size(); ++i)
      pts[i] = base[i] + 1e-3 * glm::dvec2{std::cos(phase[i] + 0.05 * f), std::sin(phase[i] + 0.05 * f)};
    algo::RepairStats st;
    if (algo::repair_by_flips(m, pts, geom::Accuracy::Float, &st)) {
      ++repaired;
      flips += st.flips;
    } else {
      algo::delaunay(pts, algo::DelaunayType::DivideAndConquer, geom::Accuracy::Float, false, m);
    }
  }
  const double per = (cpu_now() - t0) / frames;
  const double rebuild = best_of(5, [&] {
    qe::Mesh r;
    algo::delaunay(pts, algo::DelaunayType::DivideAndConquer, geom::Accuracy::Float, false, r);
  });
  std::printf("moving terrain n=10000: %.3f ms/frame (%d/%d frames repaired by flips, %.1f flips/frame; "
              "rebuild alone %.3f ms)\n",
              per * 1e3, repaired, frames, double(flips) / std::max(repaired, 1), rebuild * 1e3);
  return 0;
}
