// Subdivision benchmark: our Subdivider against OpenSubdiv 3.5 (Far) in one process.
//  1. full refinement: our rebuild (topology, positions and the qe::Mesh of the last
//     level; Catmull-Clark and Loop evaluate the points directly and leave the tables to
//     the first update) vs TopologyRefinerFactory::Create + RefineUniform + PrimvarRefiner;
//  2. position-only update: our update_positions (1 and 2 threads) vs
//     Far::StencilTable::UpdateValues and vs the PrimvarRefiner level sweep (and the
//     first update after a rebuild, which writes the tables, on its own line);
//  3. set-up for updates: our refine loop (topology of the levels above the last +
//     the tables of every level, one thread) vs StencilTableFactory::Create on an
//     already refined TopologyRefiner (OpenSubdiv's refinement not counted);
//  4. limit normals of the refined mesh (subdiv::limit_normals, 1 and 2 threads) vs
//     PrimvarRefiner::Limit with both tangents on a refiner with the last level's full
//     topology. Items 1-3 run with limit_normals off, as OpenSubdiv computes none there.
// Catmull-Clark on a 128x128-quad torus to level 3 (1.05M faces), Loop on the same
// torus triangulated (2.1M faces), and a 2000-quad cage at level 3 (update time).
// Plain timers: each figure is the best of several runs (the machine is shared).
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <numbers>
#include <vector>

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include "algorithms/subdivision/control_level.h"
#include "algorithms/subdivision/limit_normals.h"
#include "algorithms/subdivision/primal_scheme.h"
#include "algorithms/subdivision/subdivision.h"
#include "../interleaved.h"
#include "quadedge/builder.h"
#include "util/parallel.h"

using namespace OpenSubdiv;
using Clock = std::chrono::steady_clock;

namespace {

// The machine is shared by many processes, so wall time mostly measures waiting.
// Single-threaded figures are process CPU time (user + system, which includes page
// faults), best of `repeats`; two-thread figures are wall time and are only meaningful
// on an idle machine.
bool g_wall = false;
double now_ms() {
  if (g_wall) return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}
double time_ms(const std::function<void()>& f, int repeats) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = now_ms();
    f();
    best = std::min(best, now_ms() - t0);
  }
  return best;
}
double wall_ms(const std::function<void()>& f, int repeats) {
  g_wall = true;
  const double t = time_ms(f, repeats);
  g_wall = false;
  return t;
}

// Interleaved runs of ours and OpenSubdiv (interleaved.h); wall: both sides in wall
// time (for our two-thread runs; the peer runs one thread).
slv::bench::PairedRatio paired_ratio(const std::function<void()>& ours, const std::function<void()>& peer, int pairs,
                                     bool wall = false) {
  return slv::bench::interleaved_ratio(
      [wall](const std::function<void()>& f) { return wall ? wall_ms(f, 1) : time_ms(f, 1); }, ours, peer, pairs);
}

// Heap in use, including blocks glibc serves with mmap (hblkhd).
size_t heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

struct Vtx {
  double p[3];
  void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
  void AddWithWeight(const Vtx& s, float w) {
    p[0] += w * s.p[0];
    p[1] += w * s.p[1];
    p[2] += w * s.p[2];
  }
};

slv::qe::PolygonSoup torus(int nu, int nv, bool triangles) {
  slv::qe::PolygonSoup s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      s.positions.push_back({(2 + 0.7 * std::cos(v)) * std::cos(u), (2 + 0.7 * std::cos(v)) * std::sin(u), 0.7 * std::sin(v)});
    }
  auto id = [&](int i, int j) { return uint32_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      if (triangles) {
        s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        s.add_facet({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return s;
}

slv::algo::SubdivisionOptions options(slv::algo::Scheme scheme, int level, bool normals) {
  slv::algo::SubdivisionOptions o{scheme, level, slv::algo::BoundaryInterpolation::EdgeOnly};
  o.limit_normals = normals;
  return o;
}

Far::TopologyRefiner* osd_refiner(const slv::qe::PolygonSoup& soup, bool loop, int level, bool refine = true,
                                  bool full_last_level = false) {
  static std::vector<int> counts, indices;
  counts.clear();
  indices.clear();
  for (size_t f = 0; f < soup.facet_count(); ++f) {
    counts.push_back(int(soup.facet_start[f + 1] - soup.facet_start[f]));
    for (uint32_t k = soup.facet_start[f]; k < soup.facet_start[f + 1]; ++k) indices.push_back(int(soup.facet_vertices[k]));
  }
  Far::TopologyDescriptor d;
  d.numVertices = int(soup.positions.size());
  d.numFaces = int(counts.size());
  d.numVertsPerFace = counts.data();
  d.vertIndicesPerFace = indices.data();
  Sdc::Options o;
  o.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  using F = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  Far::TopologyRefiner* r = F::Create(d, F::Options(loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK, o));
  Far::TopologyRefiner::UniformOptions u(level);
  u.fullTopologyInLastLevel = full_last_level;
  if (refine) r->RefineUniform(u);
  return r;
}

void osd_primvar(Far::TopologyRefiner& r, std::vector<Vtx>& buf, int level) {
  Far::PrimvarRefiner pr(r);
  Vtx* src = buf.data();
  for (int l = 1; l <= level; ++l) {
    Vtx* dst = src + r.GetLevel(l - 1).GetNumVertices();
    pr.Interpolate(l, src, dst);
    src = dst;
  }
}

// Our refine loop alone, as the Subdivider runs it but without positions and without
// the output mesh: the topology of levels 0 .. level-1 and the tables of every level
// (the last level's rows need only its parent, so that level's topology is not built).
double our_table_build(const slv::qe::Mesh& control, slv::algo::Scheme scheme, int level) {
  using namespace slv::algo::subdiv;
  auto s = scheme == slv::algo::Scheme::Loop ? make_loop() : make_catmull_clark();
  std::vector<Level> levels(level + 1);
  std::vector<StencilTable> tables(level);  // kept between runs, as the engine keeps them
  return time_ms([&] {
    ControlLevelReport rep;
    levels[0] = control_level(control, slv::algo::BoundaryInterpolation::EdgeOnly,
                              scheme == slv::algo::Scheme::Loop, rep);
    build_incidence(levels[0]);  // the splits give their children incidence
    for (int l = 0; l < level; ++l) {
      primal_rows(levels[l], *s, tables[l]);
      if (l + 1 < level) split_primal(levels[l], s->split(), levels[l + 1]);
    }
  }, 5);
}

void run(const char* name, const slv::qe::PolygonSoup& soup, slv::algo::Scheme scheme, int level) {
  const bool loop = scheme == slv::algo::Scheme::Loop;
  slv::qe::Mesh control;
  slv::qe::build_mesh(soup, control);
  std::printf("\n== %s: %zu control faces, level %d\n", name, soup.facet_count(), level);

  // ---- 1. full refinement
  const size_t heap0 = heap_bytes();
  slv::algo::Subdivider ours;
  ours.set_threads(1);
  const double ours_full1 = time_ms([&] { ours.rebuild(control, options(scheme, level, false)); }, 5);
  const size_t ours_heap = heap_bytes() - heap0;
  ours.set_threads(2);
  const double ours_full2 = wall_ms([&] { ours.rebuild(control, options(scheme, level, false)); }, 3);
  std::printf("   refined: %zu vertices, %zu faces\n", ours.result().vertex_count(), ours.result().facet_count());

  std::vector<Vtx> buf;
  auto osd_full_run = [&] {
    Far::TopologyRefiner* r = osd_refiner(soup, loop, level);
    buf.resize(r->GetNumVerticesTotal());
    for (size_t v = 0; v < soup.positions.size(); ++v)
      buf[v] = {{soup.positions[v].x, soup.positions[v].y, soup.positions[v].z}};
    osd_primvar(*r, buf, level);
    delete r;
  };
  const double osd_full = time_ms(osd_full_run, 5);
  std::printf("1. full refinement  ours %8.1f ms (1 thread) %8.1f ms (2 threads, wall) | OSD Refine+Primvar %8.1f ms | ratio %.2fx / %.2fx\n",
              ours_full1, ours_full2, osd_full, osd_full / ours_full1, osd_full / ours_full2);
  auto rebuild = [&] { ours.rebuild(control, options(scheme, level, false)); };
  ours.set_threads(1);
  const slv::bench::PairedRatio pr1 = paired_ratio(rebuild, osd_full_run, 9);
  ours.set_threads(2);
  const slv::bench::PairedRatio pr2 = paired_ratio(rebuild, osd_full_run, 9, true);
  std::printf("   interleaved (9 alternating runs each): ratio of bests %.2fx, of pairs median %.2fx (range %.2f-%.2f)"
              " with 1 thread; %.2fx, %.2fx (%.2f-%.2f) with 2 threads (both sides wall time)\n",
              pr1.of_bests, pr1.median, pr1.lo, pr1.hi, pr2.of_bests, pr2.median, pr2.lo, pr2.hi);

  // ---- 2. position-only update
  std::vector<glm::dvec3> moved = control.position;
  for (size_t i = 0; i < moved.size(); ++i) moved[i].z += 0.01 * std::sin(double(i));
  // The first update after a rebuild also writes the tables (Catmull-Clark and Loop
  // evaluate a rebuild's points without them); the figures below are later updates.
  ours.set_threads(1);
  double first_update = 1e300, first_tables = 0;
  const size_t heap_before_tables = heap_bytes();
  for (int r = 0; r < 3; ++r) {
    ours.rebuild(control, options(scheme, level, false));
    const double t = time_ms([&] { ours.update_positions(moved); }, 1);
    if (t < first_update) {
      first_update = t;
      first_tables = ours.stats().tables_ms;
    }
  }
  const size_t tables_heap = heap_bytes() - heap_before_tables;  // written by the first update
  const double ours_up1 = time_ms([&] { ours.update_positions(moved); }, 7);
  ours.set_threads(2);
  const double ours_up2 = wall_ms([&] { ours.update_positions(moved); }, 7);

  const size_t heap1 = heap_bytes();
  Far::TopologyRefiner* r = osd_refiner(soup, loop, level);
  const size_t osd_refiner_heap = heap_bytes() - heap1;
  Far::StencilTableFactory::Options so;
  so.generateIntermediateLevels = false;
  so.generateOffsets = true;
  double osd_stencil_create = 0;
  const Far::StencilTable* st = nullptr;
  const size_t heap2 = heap_bytes();
  st = Far::StencilTableFactory::Create(*r, so);
  const size_t osd_stencil_heap = heap_bytes() - heap2;
  osd_stencil_create = time_ms([&] {
    delete st;
    st = Far::StencilTableFactory::Create(*r, so);
  }, 2);
  std::vector<Vtx> ctrl(soup.positions.size()), out(st->GetNumStencils());
  for (size_t v = 0; v < ctrl.size(); ++v) ctrl[v] = {{moved[v].x, moved[v].y, moved[v].z}};
  const double osd_stencil_update = time_ms([&] { st->UpdateValues(ctrl.data(), out.data()); }, 7);
  buf.assign(r->GetNumVerticesTotal(), Vtx{});
  std::copy(ctrl.begin(), ctrl.end(), buf.begin());
  const double osd_primvar_update = time_ms([&] { osd_primvar(*r, buf, level); }, 5);
  std::printf("2. position update  ours %8.1f ms (1 thread) %8.1f ms (2 threads, wall) | OSD StencilTable::UpdateValues %8.1f ms"
              " | OSD Primvar sweep %8.1f ms | vs stencils %.2fx / %.2fx, vs primvar %.2fx / %.2fx\n",
              ours_up1, ours_up2, osd_stencil_update, osd_primvar_update, osd_stencil_update / ours_up1,
              osd_stencil_update / ours_up2, osd_primvar_update / ours_up1, osd_primvar_update / ours_up2);
  std::printf("   first update after a rebuild (it writes the tables too) %.1f ms, of which tables %.1f ms (1 thread)\n",
              first_update, first_tables);
  ours.set_threads(1);
  const slv::bench::PairedRatio up1 = paired_ratio([&] { ours.update_positions(moved); },
                                                   [&] { st->UpdateValues(ctrl.data(), out.data()); }, 15);
  std::printf("   interleaved vs stencils (15 alternating runs, 1 thread): ratio of bests %.2fx, of pairs median %.2fx"
              " (range %.2f-%.2f)\n",
              up1.of_bests, up1.median, up1.lo, up1.hi);
  // Agreement (a sanity check that both sides computed the same thing).
  double worst = 0;
  const auto& rp = ours.result().position;
  if (rp.size() == out.size()) {
    // Vertex orders differ; compare sums of coordinates as a cheap invariant.
    double sa = 0, sb = 0;
    for (size_t i = 0; i < rp.size(); ++i) {
      sa += rp[i].x + 2 * rp[i].y + 3 * rp[i].z;
      sb += out[i].p[0] + 2 * out[i].p[1] + 3 * out[i].p[2];
    }
    worst = std::abs(sa - sb) / double(rp.size());
  }
  std::printf("   (check: mean |ours - OSD| of a coordinate sum = %.2e)\n", worst);

  // ---- 3. set-up for position updates
  const double ours_tables = our_table_build(control, scheme, level);
  const double osd_refine_only = time_ms([&] { delete osd_refiner(soup, loop, level); }, 5);
  std::printf("3. set-up           ours tables %8.1f ms | OSD StencilTableFactory::Create %8.1f ms (ratio %.1fx);"
              " ours full rebuild %8.1f ms vs OSD Refine + Create %8.1f ms (ratio %.1fx)\n",
              ours_tables, osd_stencil_create, osd_stencil_create / ours_tables, ours_full1,
              osd_refine_only + osd_stencil_create, (osd_refine_only + osd_stencil_create) / ours_full1);
  std::printf("   memory: ours (levels + buffers + result mesh) %.1f MB, + tables %.1f MB once an update wrote them"
              " | OSD refiner %.1f MB + stencil table %.1f MB | peak RSS so far %.0f MB\n",
              ours_heap / 1048576.0, tables_heap / 1048576.0, osd_refiner_heap / 1048576.0,
              osd_stencil_heap / 1048576.0, peak_rss_mb());
  delete st;
  delete r;

  // ---- 4. limit normals
  std::vector<glm::dvec3> normals;
  bool& two = slv::util::second_thread_allowed();
  const bool saved = two;
  two = false;
  slv::algo::subdiv::LimitNormals ln;
  const double ours_prep = time_ms([&] { ln.prepare(ours.result(), !loop); }, 3);
  const double ours_n1 = time_ms([&] { ln.evaluate(ours.result(), normals); }, 5);
  two = true;
  const double ours_n2 = wall_ms([&] { ln.evaluate(ours.result(), normals); }, 5);
  two = saved;
  Far::TopologyRefiner* rl = osd_refiner(soup, loop, level, true, true);
  buf.assign(rl->GetNumVerticesTotal(), Vtx{});
  std::copy(ctrl.begin(), ctrl.end(), buf.begin());
  osd_primvar(*rl, buf, level);
  const int nl = rl->GetLevel(level).GetNumVertices();
  std::vector<Vtx> lpos(nl), t1(nl), t2(nl);
  const Vtx* last = buf.data() + (buf.size() - size_t(nl));
  const double osd_limit = time_ms([&] { Far::PrimvarRefiner(*rl).Limit(last, lpos, t1, t2); }, 5);
  std::printf("4. limit normals    ours %8.1f ms (1 thread) %8.1f ms (2 threads, wall) | OSD PrimvarRefiner::Limit"
              " (position + 2 tangents) %8.1f ms | ratio %.2fx / %.2fx; ours ring table (once per rebuild) %.1f ms\n",
              ours_n1, ours_n2, osd_limit, osd_limit / ours_n1, osd_limit / ours_n2, ours_prep);
  delete rl;
}

}  // namespace

int main(int argc, char** argv) {
  // Steady state, as in an editor that rebuilds the same node again and again: freed
  // memory stays in the process, so neither side pays fresh page faults on every run
  // (on this virtual machine those cost more than the work). "--cold" keeps glibc's
  // defaults.
  const bool cold = argc > 1 && std::string(argv[1]) == "--cold";
  if (!cold) {
    mallopt(M_MMAP_MAX, 0);              // big blocks from the heap, not fresh mmaps
    mallopt(M_TRIM_THRESHOLD, 1 << 30);  // and kept when freed
  }
  std::printf("slideview subdivision benchmark, %s memory (best of several runs; ratios > 1 mean we are faster)\n",
              cold ? "cold" : "warm");
  run("Catmull-Clark, torus 128x128", torus(128, 128, false), slv::algo::Scheme::CatmullClark, 3);
  run("Loop, torus 128x128 triangulated", torus(128, 128, true), slv::algo::Scheme::Loop, 3);
  {
    slv::qe::Mesh cage;
    slv::qe::build_mesh(torus(50, 40, false), cage);
    slv::algo::Subdivider s;
    s.rebuild(cage, options(slv::algo::Scheme::CatmullClark, 3, true));  // as the node runs it
    std::vector<glm::dvec3> p = cage.position;
    for (auto& q : p) q.z += 0.01;
    s.set_threads(1);
    const double first = time_ms([&] { s.update_positions(p); }, 1);
    std::printf("\n2000-quad cage, Catmull-Clark level 3 (%zu faces): first position update after the rebuild"
                " (it writes the tables: %.2f ms) %.2f ms, 1 thread",
                s.result().facet_count(), s.stats().tables_ms, first);
    for (int threads : {1, 2}) {
      s.set_threads(threads);
      slv::util::second_thread_allowed() = threads == 2;  // the normals' split too
      const double t = threads == 1 ? time_ms([&] { s.update_positions(p); }, 20) : wall_ms([&] { s.update_positions(p); }, 20);
      std::printf("\n2000-quad cage, Catmull-Clark level 3 (%zu faces): position update with limit normals %.2f ms"
                  " (normals %.2f ms) with %d thread%s (60 Hz frame: 16.7 ms); rebuild %.1f ms\n",
                  s.result().facet_count(), t, s.stats().normals_ms, threads, threads == 1 ? "" : "s",
                  s.stats().build_ms);
    }
  }
  return 0;
}
