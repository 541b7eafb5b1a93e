// The delaunay() entry point: input checks, duplicate merging, degenerate shortcuts,
// dispatch to the algorithm and accuracy, faces, and the triangle-count check.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <type_traits>

#include <glm/common.hpp>

#include "algorithms/delaunay/dt_internal.h"
#include "quadedge/checks.h"
#include "quadedge/mesh_access.h"

namespace slv::algo {

const char* to_string(DelaunayType t) {
  switch (t) {
    case DelaunayType::Incremental: return "INCREMENTAL";
    case DelaunayType::IncrementalSlow: return "INCREMENTAL_SLOW";
    case DelaunayType::IncrementalNoBound: return "INCREMENTAL_NO_BOUND";
    case DelaunayType::DivideAndConquer: return "DIVIDE_AND_CONQUER";
    case DelaunayType::DivideAndConquerAlternating: return "DIVIDE_AND_CONQUER_ALTERNATING";
    case DelaunayType::ConvexHull: return "CONVEX_HULL";
  }
  return "?";
}

namespace dt {

void Job::inconsistent(const std::string& what) {
  if (!res->inconsistent)
    res->warnings.push_back("terrain: FLOAT_NAIVE predicates contradicted each other (" +
                            what + "); the triangulation may be wrong: use SLF_FLOAT");
  res->inconsistent = true;
}

void dedupe(const std::vector<glm::dvec2>& pts, Job& job) {
  const uint32_t n = static_cast<uint32_t>(pts.size());
  struct Key {
    double x, y;
    uint32_t id;
  };
  // Lexicographic sort in two steps: a counting pass into buckets of x (the bucket is a
  // monotone function of x, so bucket order agrees with x order), then each bucket
  // sorted on its own, in cache. Uniform input gives buckets of a few points; any
  // input is sorted correctly (one big bucket at worst: a plain sort).
  auto before = [](const Key& p, const Key& q) {
    return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.id < q.id)));
  };
  double lo = n ? pts[0].x : 0, hi = lo;
  for (const auto& p : pts) { lo = std::min(lo, p.x); hi = std::max(hi, p.x); }
  const uint32_t nb = std::max<uint32_t>(1, std::min<uint32_t>(n / 4, 1u << 20));
  const double ext = hi - lo;
  const double scale = ext > 0 && std::isfinite(ext) ? nb / ext : 0.0;
  auto bucket = [&](double x) {
    return std::min<uint32_t>(nb - 1, uint32_t((x - lo) * scale));
  };
  std::vector<uint32_t> start(nb + 1, 0);
  for (const auto& p : pts) ++start[bucket(p.x) + 1];
  for (uint32_t b = 0; b < nb; ++b) start[b + 1] += start[b];
  std::vector<Key> keys;
  big_resize(keys, n);
  {
    std::vector<uint32_t> at(start.begin(), start.end() - 1);
    for (uint32_t i = 0; i < n; ++i) keys[at[bucket(pts[i].x)]++] = {pts[i].x, pts[i].y, i};
  }
  for (uint32_t b = 0; b < nb; ++b)
    if (start[b + 1] - start[b] > 1)
      std::sort(keys.begin() + start[b], keys.begin() + start[b + 1], before);
  big_resize(job.res->representative, n);
  job.distinct.clear();
  qe::reserve_big(job.distinct, n);
  job.sorted.clear();
  qe::reserve_big(job.sorted, n);
  for (size_t k = 0; k < n; ++k) {
    const uint32_t i = keys[k].id;
    if (k > 0 && keys[k].x == keys[k - 1].x && keys[k].y == keys[k - 1].y) {
      job.res->representative[i] = job.distinct.back();  // the smallest id of the group
    } else {
      job.distinct.push_back(i);
      job.sorted.push_back({keys[k].x, keys[k].y});
      job.res->representative[i] = i;
    }
  }
}

bool all_collinear(const std::vector<glm::dvec2>& pts, const std::vector<uint32_t>& ids,
                   std::vector<uint32_t>& chain) {
  if (ids.size() < 3) {
    chain = ids;
    return true;
  }
  const glm::dvec2 &a = pts[ids.front()], &b = pts[ids.back()];
  for (uint32_t i : ids)
    if (geom::orient2d_t<geom::Accuracy::Float>(a, b, pts[i]) != 0) return false;
  chain = ids;  // lexicographic order is the order along the line
  return true;
}


template <geom::Accuracy A>
void mark_hull(Job& job) {
  // On the contiguous sorted copy (positions k of `sorted`, not input ids): the scan
  // then reads memory in order instead of gathering from the whole input.
  const auto& p = job.sorted;
  const uint32_t m = uint32_t(p.size());
  job.on_hull.assign(job.pts->size(), 0);
  std::vector<uint32_t> h;
  big_resize(h, m + 1);
  auto chain = [&](uint32_t first, int step) {
    size_t k = 0;
    for (uint32_t j = 0, i = first; j < m; ++j, i += step) {
      while (k >= 2 && geom::orient2d_t<A>(p[h[k - 2]], p[h[k - 1]], p[i]) < 0) --k;
      h[k++] = i;
    }
    for (size_t i = 0; i < k; ++i) job.on_hull[job.distinct[h[i]]] = 1;
  };
  chain(0, 1);
  chain(m - 1, -1);
  job.hull_count = 0;
  for (uint32_t i : job.distinct) job.hull_count += job.on_hull[i];
}
template void mark_hull<geom::Accuracy::FloatNaive>(Job&);
template void mark_hull<geom::Accuracy::Float>(Job&);

// Hilbert curve index of (x, y) on a 2^16 grid: the classic rotate-and-flip loop
// (for each level from the top: quadrant digit (3 rx) ^ ry, then for ry = 0 flip both
// coordinates if rx = 1 and swap them), with the pending flip and swap kept as state
// applied on the fly instead of rewriting x and y, so the loop has no branches.
static uint32_t hilbert_key(uint32_t x, uint32_t y) {
  uint32_t d = 0, swapped = 0, flip = 0;
  for (int b = 15; b >= 0; --b) {
    const uint32_t xs = swapped ? y : x, ys = swapped ? x : y;
    const uint32_t rx = ((xs ^ flip) >> b) & 1u, ry = ((ys ^ flip) >> b) & 1u;
    d = (d << 2) | ((3u * rx) ^ ry);
    const uint32_t turn = ry ^ 1u;
    flip ^= 0u - (turn & rx);
    swapped ^= turn;
  }
  return d;
}

// splitmix64: a per-point random number from its index, so that no shuffle (and no
// random memory access) is needed to draw the rounds.
static uint64_t mix(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

void brio_order(const Job& job, uint64_t seed, std::vector<uint32_t>& order,
                std::vector<glm::dvec2>& local) {
  const auto& pts = job.sorted;
  const size_t n = pts.size();
  big_resize(order, n);
  big_resize(local, n);
  if (n == 0) return;
  // Rounds ..., n/8, n/4, n/2 of Amenta, Choi and Rote's BRIO: a point is in the last
  // round with probability 1/2, the one before with 1/4, ..., the first round taking
  // what is left (about 64 points). Key = round above the Hilbert index on a 2^12 grid
  // over the bounding box (the top 24 bits of the 2^16 one: cells far smaller than the
  // point spacing up to ~10^7 points), so one sort gives the rounds in order, each
  // along the curve, and the key fits 32 bits.
  int rounds = 0;
  for (size_t m = n; m > 64; m /= 2) ++rounds;
  glm::dvec2 mn = pts[0], mx = mn;
  for (const auto& p : pts) { mn = glm::min(mn, p); mx = glm::max(mx, p); }
  const double ext = std::max(mx.x - mn.x, mx.y - mn.y);
  const double scale = ext > 0 ? 65535.0 / ext : 0;
  // Records carry the coordinates, so the sorted order comes out with its points
  // contiguous and nothing is gathered from random places afterwards.
  struct Rec {
    glm::dvec2 p;
    uint32_t key, id;
  };
  std::vector<Rec> a, b;
  big_resize(a, n);
  big_resize(b, n);
  for (size_t k = 0; k < n; ++k) {
    const glm::dvec2 q = (pts[k] - mn) * scale;
    const int from_last = __builtin_ctzll(mix(seed ^ (uint64_t(k) * 0x2545f4914f6cdd1dull)) | (1ull << 62));
    const uint32_t round = uint32_t(std::max(0, rounds - 1 - from_last));
    a[k] = {pts[k], (round << 24) | (hilbert_key(uint32_t(q.x), uint32_t(q.y)) >> 8),
            job.distinct[k]};
  }
  // LSD radix sort, 10 bits a pass, over the 24 curve bits and the round bits (stable;
  // 3 passes for up to 2^6 rounds: the records are big, so the passes are what costs).
  constexpr int kDigit = 10;
  constexpr uint32_t kMask = (1u << kDigit) - 1;
  const int top = 24 + (rounds > 0 ? 32 - __builtin_clz(uint32_t(rounds)) : 0);
  std::vector<size_t> count(kMask + 2);
  for (int shift = 0; shift < top; shift += kDigit) {
    std::fill(count.begin(), count.end(), 0);
    for (const Rec& r : a) ++count[((r.key >> shift) & kMask) + 1];
    if (count[((a[0].key >> shift) & kMask) + 1] == n) continue;  // one digit: no move
    for (uint32_t d = 0; d <= kMask; ++d) count[d + 1] += count[d];
    for (const Rec& r : a) b[count[(r.key >> shift) & kMask]++] = r;
    a.swap(b);
  }
  for (size_t k = 0; k < n; ++k) {
    order[k] = a[k].id;
    local[k] = a[k].p;
  }
}

}  // namespace dt

DelaunayResult delaunay(const std::vector<glm::dvec2>& pts, DelaunayType type,
                        geom::Accuracy acc, bool randomize, qe::Mesh& out) {
  using namespace dt;
  const auto t0 = std::chrono::steady_clock::now();
  DelaunayResult res;
  res.stats.input_points = pts.size();
  out.clear();
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y)) {
      res.ok = false;
      res.errors.push_back("terrain: point " + std::to_string(i) +
                           " has a non-finite coordinate");
      out.rebuild_faces([](QEdge) { return true; });
      return res;
    }
  }
  // Divide and conquer and the incremental types write their edges and faces in one go
  // (FlatMesh::write_to), which sizes the edge arrays itself, on huge pages: reserving
  // them here would take plain pages.
  const bool bulk_edges = type != DelaunayType::ConvexHull;
  if (!bulk_edges) out.reserve(0, 3 * pts.size(), 0);
  const size_t n = pts.size();
  const bool two = util::use_two_threads(n, kTwoThreadPoints);
  // With two threads the second one, beside the sort, also touches the pages of the
  // result's edge and face arrays (up to their size for a full triangulation: 3n
  // edges, 2n faces), which are then written after the build on the critical path:
  // there they are reused, not faulted in (first-touch faults are the dearest part
  // of those writes on this kind of machine). The arrays are left empty.
  auto touch = [](auto& v, size_t k) {
    qe::assign_big(v, k, typename std::decay_t<decltype(v)>::value_type{});
    v.clear();
  };
  auto vertices = [&] {
    qe::reserve_big(out.position, n);
    qe::reserve_big(qe::MeshAccess::vertex_edge(out), n);
    qe::reserve_big(out.vertex_corner, n);
    qe::reserve_big(out.vertex_sharpness, n);
    qe::reserve_big(out.face_hole, 2 * n);
    qe::reserve_big(out.face_surface, 2 * n);
    qe::reserve_big(qe::MeshAccess::face_edge(out), 2 * n);
    // All vertices at once (add_vertex per point grows five arrays one by one).
    out.position.resize(n);
    for (size_t i = 0; i < n; ++i) out.position[i] = {pts[i].x, pts[i].y, 0.0};
    qe::MeshAccess::size_vertices(out);
    if (two && bulk_edges) {
      touch(qe::MeshAccess::onext(out), 12 * n);
      touch(qe::MeshAccess::org(out), 12 * n);
      touch(out.edge_sharpness, 3 * n);
      touch(out.face_hole, 2 * n);
      touch(out.face_surface, 2 * n);
      touch(qe::MeshAccess::face_edge(out), 2 * n);
    }
  };
  Job job;
  job.pts = &pts;
  job.res = &res;
  job.randomize = randomize;
  // The sorted distinct points and the output's vertices are independent (`job` and
  // res.representative, `out`): a second thread may write the latter (mostly
  // first-touch page faults) while this one sorts.
  run_two(two, res.stats, [&] { dedupe(pts, job); }, vertices);
  res.stats.distinct_points = job.distinct.size();
  if (job.distinct.size() < pts.size())
    res.warnings.push_back("terrain: " + std::to_string(pts.size() - job.distinct.size()) +
                           " duplicate point(s) merged");
  const bool naive = acc == geom::Accuracy::FloatNaive;
  std::vector<uint32_t> chain;
  if (all_collinear(pts, job.distinct, chain)) {  // also true for < 3 points
    if (job.distinct.size() >= 3)
      res.warnings.push_back("terrain: all points are collinear: no triangles");
    if (job.distinct.size() >= 2) {
      if (type == DelaunayType::DivideAndConquer ||
          type == DelaunayType::DivideAndConquerAlternating) {
        // Divide and conquer handles collinear input itself: let it.
        if (naive) divide_and_conquer<geom::Accuracy::FloatNaive>(job, out, type != DelaunayType::DivideAndConquer);
        else divide_and_conquer<geom::Accuracy::Float>(job, out, type != DelaunayType::DivideAndConquer);
      } else {
        build_chain(chain, out);
      }
    }
    res.stats.hull_points = job.distinct.size();
    Geo<geom::Accuracy::Float> g{pts.data()};
    make_faces(out, g);
  } else {
    const bool dc = type == DelaunayType::DivideAndConquer ||
                    type == DelaunayType::DivideAndConquerAlternating;
    auto run = [&](auto tag) {
      constexpr geom::Accuracy A = decltype(tag)::value;
      // Divide and conquer reads the hull off its result (its outer face); the others
      // need the hull points beforehand (pocket filling, cocircular fan).
      if (!dc) mark_hull<A>(job);
      switch (type) {
        case DelaunayType::Incremental: incremental<A>(job, out, true, false); break;
        case DelaunayType::IncrementalSlow: incremental<A>(job, out, true, true); break;
        case DelaunayType::IncrementalNoBound: incremental<A>(job, out, false, false); break;
        case DelaunayType::DivideAndConquer: divide_and_conquer<A>(job, out, false); break;
        case DelaunayType::DivideAndConquerAlternating: divide_and_conquer<A>(job, out, true); break;
        case DelaunayType::ConvexHull: lifted_hull<A>(job, out); break;
      }
      Geo<A> g{pts.data()};
      if (!bulk_edges) make_faces(out, g);  // the others wrote their faces
    };
    if (naive) {
      run(std::integral_constant<geom::Accuracy, geom::Accuracy::FloatNaive>{});
      // Naive signs can make facets that do not tile the plane (the lifted hull of 5
      // cocircular points gave a vertex with two fans). Spec 11.2: end, say so, and give
      // the triangulation exact signs give rather than a broken mesh.
      if (!qe::check_mesh(out, 3).empty()) {
        job.inconsistent("the result was not a triangulation; built again with filtered exact predicates");
        out.clear();
        vertices();
        run(std::integral_constant<geom::Accuracy, geom::Accuracy::Float>{});
      }
    } else {
      run(std::integral_constant<geom::Accuracy, geom::Accuracy::Float>{});
    }
    res.stats.hull_points = job.hull_count;
    const size_t expect = 2 * job.distinct.size() - job.hull_count - 2;
    if (out.facet_count() != expect) {
      if (naive) job.inconsistent("wrong triangle count");
      else
        res.warnings.push_back("terrain: internal error: " + std::to_string(out.facet_count()) +
                               " triangles, expected " + std::to_string(expect));
    }
  }
  res.stats.triangles = out.facet_count();
  res.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace slv::algo
