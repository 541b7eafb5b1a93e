// Randomized Quickhull in 3D (Barber, Dobkin, Huhdanpaa 1996, with Clarkson-Shor
// style conflict lists): the generic core shared by the convexhull node (points in
// space) and the CONVEX_HULL Delaunay type (points lifted to the paraboloid).
//
// The geometry is a policy, so the same code serves both uses:
//   size()                    number of input points
//   pos(i)                    double coordinates, used ONLY for heuristics (the
//                             farthest point of a conflict list, the initial simplex)
//   orient(a, b, c, d)        exact sign: > 0 when d is beyond the plane of the
//                             outward-oriented triangle (a, b, c)
//   collinear(a, b, c)        exact
//   kPlaneFilter              true when pos() are the true coordinates and orient()
//                             is orient3d of them: facets then keep their plane and
//                             the test "is d above facet f" is one dot product
//                             filtered by CGAL's semi-static error bound for
//                             Orientation_3 (5.1107127829973299e-15 max|b-a|
//                             max|c-a| max|d-a|, with our expansion being CGAL's on
//                             the transposed matrix), the exact orient() only when
//                             that cannot decide
//   kNaive                    with kPlaneFilter: orient() directly, unfiltered
// Every topological decision is a sign of orient(), so with exact signs the result is
// the exact hull; with FloatNaive signs the loop still terminates (each iteration
// consumes one conflict point) and a horizon that is not a simple cycle is reported.
//
// Points on the hull boundary that are not vertices (in a facet or on an edge) and
// duplicates are dropped; coplanar adjacent facets are kept as separate triangles.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace slv::algo::quickhull {

inline constexpr uint32_t kNo = 0xffffffffu;

enum class Shape { Empty, Point, Segment, Polygon, Polyhedron };

struct Triangles {
  // Outward-oriented triangles (counter-clockwise seen from outside); nbr[t][i] is the
  // triangle across the edge v[t][i] -> v[t][(i+1)%3].
  std::vector<std::array<uint32_t, 3>> v;
  std::vector<std::array<uint32_t, 3>> nbr;
};

struct Result {
  Shape shape = Shape::Empty;
  Triangles tris;                   // Shape::Polyhedron only
  std::array<uint32_t, 4> simplex{kNo, kNo, kNo, kNo};  // a, b (segment), c (polygon)
  size_t iterations = 0;            // points added after the initial simplex
  size_t orient_tests = 0;
  bool seeded = false;              // started from the seed polytope (seed_polytope)
  bool inconsistent = false;        // a non-simple horizon was met (FloatNaive only)
};

// Seeding (kPlaneFilter geometries with at least kSeedMin points): the hull is started
// from the hull of the extreme points in 26 directions instead of a tetrahedron, and
// one sequential pass drops every point inside that polytope (most of a cube or a ball)
// with a vectorisable plane test, before any conflict list exists.
inline constexpr uint32_t kSeedMin = 4096;

// A per-point map to a face id, kNo by default, over zero-filled memory (value stored
// xor kNo): calloc hands out untouched pages, so only the pages of hull vertices are
// ever faulted in, instead of an n-sized fill per run.
class VertexMap {
 public:
  VertexMap() = default;
  VertexMap(const VertexMap&) = delete;
  VertexMap& operator=(const VertexMap&) = delete;
  ~VertexMap() { std::free(a_); }
  void reset(size_t n) {
    std::free(a_);
    a_ = static_cast<uint32_t*>(std::calloc(n ? n : 1, sizeof(uint32_t)));
    if (!a_) throw std::bad_alloc();
  }
  uint32_t get(uint32_t i) const { return a_[i] ^ kNo; }
  void set(uint32_t i, uint32_t v) { a_[i] = v ^ kNo; }

 private:
  uint32_t* a_ = nullptr;
};

template <class Geo, bool kSeedable = true>
class Quickhull {
 public:
  Quickhull(const Geo& geo, uint64_t seed) : g_(geo), seed_(seed) {}

  Result run() {
    Result r;
    const uint32_t n = static_cast<uint32_t>(g_.size());
    if (n == 0) return r;
    bool seeded = false;
    if constexpr (kSeedable && Geo::kPlaneFilter) {
      if (n >= kSeedMin) seeded = seed_polytope(r);
    }
    if (!seeded) {
      if (!initial_simplex(r)) return r;
      assign_initial(n);
    }
    r.shape = Shape::Polyhedron;
    loop(r);
    collect(r);
    r.orient_tests = tests_;
    r.seeded = seeded;
    return r;
  }

 private:
  // A conflict point with its coordinates beside it: the re-filing loops then read
  // memory sequentially instead of gathering from the whole input array.
  struct Conflict {
    glm::dvec3 pos;
    uint32_t id;
  };
  struct Face {
    std::array<uint32_t, 3> v;
    std::array<uint32_t, 3> n;
    glm::dvec3 normal;  // heuristic only
    double offset;
    // The plane filter (kPlaneFilter): a, the minors of (b-a, c-a), max|b-a| max|c-a|.
    glm::dvec3 a;
    double m01 = 0, m02 = 0, m12 = 0, mpr = 0;
    bool in_range = false;
    uint32_t far = kNo;
    double fardist = 0;
    uint32_t stamp = 0;
    int8_t visible = 0;
    bool alive = true;
    std::vector<Conflict> out;
  };

  // Sign of orient(f.v, p); `dist` receives a value that grows with the distance of
  // p above f (for the farthest-point choice).
  int orient(const Face& f, uint32_t p, double* dist = nullptr) {
    return orient(f, Conflict{g_.pos(p), p}, dist);
  }
  int orient(const Face& f, const Conflict& c, double* dist = nullptr) {
    ++tests_;
    const uint32_t p = c.id;
    if constexpr (Geo::kPlaneFilter) {
      const glm::dvec3 d = c.pos - f.a;
      const double det = f.m01 * d.z - f.m02 * d.y + f.m12 * d.x;
      if (dist) *dist = det;
      if constexpr (Geo::kNaive) {
        // The plain determinant relative to p (exactly 0 when p is a vertex of f, which
        // the plane form is not): naive, but never re-inserts a hull vertex.
        return g_.orient(f.v[0], f.v[1], f.v[2], p);
      } else {
        const double mz = std::max(std::abs(d.x), std::max(std::abs(d.y), std::abs(d.z)));
        const double bound = 5.1107127829973299e-15 * f.mpr * mz;
        if (f.in_range && mz >= 1e-97 && mz <= 1e102 && (det > bound || -det > bound))
          return det > 0 ? 1 : -1;
        return g_.orient(f.v[0], f.v[1], f.v[2], p);
      }
    } else {
      if (dist) *dist = glm::dot(f.normal, c.pos) - f.offset;
      return g_.orient(f.v[0], f.v[1], f.v[2], p);
    }
  }

  uint32_t new_face(uint32_t a, uint32_t b, uint32_t c) {
    uint32_t id;
    if (!free_.empty()) {
      id = free_.back();
      free_.pop_back();
    } else {
      id = static_cast<uint32_t>(faces_.size());
      faces_.emplace_back();
    }
    Face& f = faces_[id];
    f.v = {a, b, c};
    f.n = {kNo, kNo, kNo};
    const glm::dvec3 pa = g_.pos(a);
    f.normal = glm::cross(g_.pos(b) - pa, g_.pos(c) - pa);
    f.offset = glm::dot(f.normal, pa);
    if constexpr (Geo::kPlaneFilter) {
      const glm::dvec3 pq = g_.pos(b) - pa, pr = g_.pos(c) - pa;
      f.a = pa;
      // CGAL::determinant's minors on the transposed matrix (rows x, y, z).
      f.m01 = pq.x * pr.y - pq.y * pr.x;
      f.m02 = pq.x * pr.z - pq.z * pr.x;
      f.m12 = pq.y * pr.z - pq.z * pr.y;
      const double mq = std::max(std::abs(pq.x), std::max(std::abs(pq.y), std::abs(pq.z)));
      const double mr = std::max(std::abs(pr.x), std::max(std::abs(pr.y), std::abs(pr.z)));
      f.mpr = mq * mr;
      f.in_range = std::min(mq, mr) >= 1e-97 && std::max(mq, mr) <= 1e102;
    }
    f.far = kNo;
    f.fardist = -1;
    f.alive = true;
    f.out.clear();
    return id;
  }

  void add_conflict(uint32_t fi, const Conflict& c, double d) {
    Face& f = faces_[fi];
    if (f.out.empty() || d > f.fardist) {
      f.far = c.id;
      f.fardist = d;
    }
    f.out.push_back(c);
  }

  // Extreme points in x, then the farthest from their line, then from their plane.
  // Distances are heuristics; each degeneracy is confirmed by an exact test.
  bool initial_simplex(Result& r) {
    const uint32_t n = static_cast<uint32_t>(g_.size());
    uint32_t a = 0, b = 0;
    for (uint32_t i = 1; i < n; ++i) {
      const glm::dvec3 p = g_.pos(i);
      const glm::dvec3 pa = g_.pos(a), pb = g_.pos(b);
      if (p.x < pa.x || (p.x == pa.x && (p.y < pa.y || (p.y == pa.y && p.z < pa.z)))) a = i;
      if (p.x > pb.x || (p.x == pb.x && (p.y > pb.y || (p.y == pb.y && p.z > pb.z)))) b = i;
    }
    r.simplex[0] = a;
    if (g_.pos(a) == g_.pos(b)) {
      r.shape = Shape::Point;
      return false;
    }
    r.simplex[1] = b;
    const glm::dvec3 pa = g_.pos(a), ab = g_.pos(b) - pa;
    uint32_t c = kNo;
    double best = -1;
    for (uint32_t i = 0; i < n; ++i) {
      const double d = glm::dot(glm::cross(ab, g_.pos(i) - pa), glm::cross(ab, g_.pos(i) - pa));
      if (d > best) { best = d; c = i; }
    }
    if (g_.collinear(a, b, c)) {
      c = kNo;
      for (uint32_t i = 0; i < n && c == kNo; ++i)
        if (!g_.collinear(a, b, i)) c = i;
    }
    if (c == kNo) {
      r.shape = Shape::Segment;
      return false;
    }
    r.simplex[2] = c;
    const glm::dvec3 nrm = glm::cross(ab, g_.pos(c) - pa);
    uint32_t d = kNo;
    best = -1;
    for (uint32_t i = 0; i < n; ++i) {
      const double h = std::abs(glm::dot(nrm, g_.pos(i) - pa));
      if (h > best) { best = h; d = i; }
    }
    int o = g_.orient(a, b, c, d);
    if (o == 0) {
      d = kNo;
      for (uint32_t i = 0; i < n && d == kNo; ++i)
        if ((o = g_.orient(a, b, c, i)) != 0) d = i;
    }
    if (d == kNo) {
      r.shape = Shape::Polygon;
      return false;
    }
    r.simplex[3] = d;
    if (o > 0) std::swap(b, c);  // now d is below (a, b, c)
    const uint32_t f0 = new_face(a, b, c), f1 = new_face(a, d, b), f2 = new_face(b, d, c),
                   f3 = new_face(c, d, a);
    // Edge i of each face runs v[i] -> v[i+1]; wire the six shared edges.
    faces_[f0].n = {f1, f2, f3};   // ab|ad b, bc|bd c, ca|cd a
    faces_[f1].n = {f3, f2, f0};   // ad|da, db|bd, ba|ab
    faces_[f2].n = {f1, f3, f0};   // bd|db, dc|cd, cb|bc
    faces_[f3].n = {f2, f1, f0};   // cd|dc, da|ad, ac|ca
    return true;
  }

  // The geometry seen through a subset of the points (the seed candidates).
  struct SubGeo {
    static constexpr bool kPlaneFilter = Geo::kPlaneFilter;
    static constexpr bool kNaive = Geo::kNaive;
    const Geo& g;
    const std::vector<uint32_t>& id;
    size_t size() const { return id.size(); }
    glm::dvec3 pos(uint32_t i) const { return g.pos(id[i]); }
    int orient(uint32_t a, uint32_t b, uint32_t c, uint32_t d) const {
      return g.orient(id[a], id[b], id[c], id[d]);
    }
    bool collinear(uint32_t a, uint32_t b, uint32_t c) const {
      return g.collinear(id[a], id[b], id[c]);
    }
  };

  // Starts the hull from the hull of the extreme points in the 26 directions
  // {-1, 0, 1}^3 \ {0} (found by double dot products: a heuristic, any choice of
  // input points is correct) and files every point outside it; the points inside are
  // dropped here, each with one pass over the (at most 48) seed planes. Returns false,
  // having changed nothing, when those points do not span space (then the tetrahedron
  // start sorts out the degenerate shapes) or naive signs contradict each other.
  bool seed_polytope(Result& r) {
    const uint32_t n = static_cast<uint32_t>(g_.size());
    constexpr int kAxes = 13;
    double hi[kAxes], lo[kAxes];
    uint32_t ihi[kAxes], ilo[kAxes];
    auto dots = [](const glm::dvec3& p, double* v) {
      const double xy = p.x + p.y, xmy = p.x - p.y;
      v[0] = p.x; v[1] = p.y; v[2] = p.z;
      v[3] = xy; v[4] = xmy; v[5] = p.x + p.z; v[6] = p.x - p.z;
      v[7] = p.y + p.z; v[8] = p.y - p.z;
      v[9] = xy + p.z; v[10] = xy - p.z; v[11] = xmy + p.z; v[12] = xmy - p.z;
    };
    dots(g_.pos(0), hi);
    for (int k = 0; k < kAxes; ++k) { lo[k] = hi[k]; ihi[k] = ilo[k] = 0; }
    for (uint32_t i = 1; i < n; ++i) {
      double v[kAxes];
      dots(g_.pos(i), v);
      for (int k = 0; k < kAxes; ++k) {
        if (v[k] > hi[k]) { hi[k] = v[k]; ihi[k] = i; }
        if (v[k] < lo[k]) { lo[k] = v[k]; ilo[k] = i; }
      }
    }
    std::vector<uint32_t> ids(ihi, ihi + kAxes);
    ids.insert(ids.end(), ilo, ilo + kAxes);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    const SubGeo sg{g_, ids};
    Quickhull<SubGeo, false> sub(sg, seed_);
    Result sr = sub.run();
    if (sr.shape != Shape::Polyhedron || sr.inconsistent) return false;
    tests_ += sr.orient_tests;
    const size_t nf = sr.tris.v.size();
    for (size_t t = 0; t < nf; ++t) {
      const auto& v = sr.tris.v[t];
      new_face(ids[v[0]], ids[v[1]], ids[v[2]]);
      faces_[t].n = sr.tris.nbr[t];
    }
    r.simplex = {ids[sr.tris.v[0][0]], ids[sr.tris.v[0][1]], ids[sr.tris.v[0][2]], kNo};

    // The plane pass. lim[f] is the filter bound of orient() with max|p - a| replaced
    // by its largest value over the bounding box (lo/hi of the three axes are the box,
    // and rounding is monotone, so it bounds the computed max|p - a| of every point):
    // det < -lim[f] is then a certified "p is not above f" by the same argument as in
    // orient(), the range conditions included (|det| <= 6 mpr max|p-a| forces
    // max|p-a| >= 8.5e-16 M >= 1e-97 for M >= 1e-80). Anything else goes to orient().
    struct Plane { double ax, ay, az, m01, m02, m12, nlim; };
    std::array<Plane, 64> pl;
    for (size_t f = 0; f < nf; ++f) {
      const Face& fc = faces_[f];
      const double m = std::max({hi[0] - fc.a.x, fc.a.x - lo[0], hi[1] - fc.a.y,
                                 fc.a.y - lo[1], hi[2] - fc.a.z, fc.a.z - lo[2]});
      const bool ok = !Geo::kNaive && fc.in_range && m >= 1e-80 && m <= 1e102;
      pl[f] = {fc.a.x, fc.a.y, fc.a.z, fc.m01, fc.m02, fc.m12,
               ok ? -(5.1107127829973299e-15 * fc.mpr * m) : -HUGE_VAL};
    }
    tests_ += size_t(n) * nf;
    double det[64];
    for (uint32_t i = 0; i < n; ++i) {
      const glm::dvec3 p = g_.pos(i);
      bool maybe = false;
      for (size_t f = 0; f < nf; ++f) {
        const Plane& q = pl[f];
        const double dx = p.x - q.ax, dy = p.y - q.ay, dz = p.z - q.az;
        det[f] = q.m01 * dz - q.m02 * dy + q.m12 * dx;  // the expression of orient()
        maybe |= !(det[f] < q.nlim);
      }
      if (!maybe) continue;
      if (std::binary_search(ids.begin(), ids.end(), i)) continue;  // a seed point
      const Conflict c{p, i};
      for (size_t f = 0; f < nf; ++f) {
        if (det[f] < pl[f].nlim) continue;
        double d;
        if (orient(faces_[f], c, &d) > 0) {
          add_conflict(uint32_t(f), c, d);
          break;
        }
      }
    }
    for (uint32_t f = 0; f < nf; ++f)
      if (!faces_[f].out.empty()) stack_.push_back(f);
    return true;
  }

  void assign_initial(uint32_t n) {
    // Random order (fixed seed): decides which facet each point is filed under and
    // so the insertion order, which is what gives Quickhull its expected bounds.
    // The permutation shuffles blocks of 1024 points and the points inside each block:
    // random, yet every block is read from one stretch of memory (a full random
    // permutation of 10^6 points costs a cache miss per point).
    std::vector<uint32_t> order(n);
    std::mt19937_64 rng(seed_);
    const uint32_t block = 1024, nb = (n + block - 1) / block;
    std::vector<uint32_t> blocks(nb);
    for (uint32_t b = 0; b < nb; ++b) blocks[b] = b;
    std::shuffle(blocks.begin(), blocks.end(), rng);
    size_t k = 0;
    for (uint32_t b : blocks) {
      const size_t lo = k;
      for (uint32_t i = b * block; i < std::min(n, (b + 1) * block); ++i) order[k++] = i;
      std::shuffle(order.begin() + lo, order.begin() + k, rng);
    }
    for (uint32_t p : order) {
      if (p == faces_[0].v[0] || p == faces_[0].v[1] || p == faces_[0].v[2] ||
          p == faces_[1].v[1])
        continue;  // the simplex itself
      const Conflict c{g_.pos(p), p};
      for (uint32_t f = 0; f < 4; ++f) {
        double d;
        if (orient(faces_[f], c, &d) > 0) {
          add_conflict(f, c, d);
          break;
        }
      }
    }
    for (uint32_t f = 0; f < 4; ++f)
      if (!faces_[f].out.empty()) stack_.push_back(f);
  }

  void loop(Result& r) {
    const uint32_t n = static_cast<uint32_t>(g_.size());
    start_.reset(n);
    end_.reset(n);
    std::vector<uint32_t> visible, fresh;
    std::vector<Conflict> pool;
    std::vector<std::pair<uint32_t, int>> horizon;
    while (!stack_.empty()) {
      const uint32_t f0 = stack_.back();
      stack_.pop_back();
      if (!faces_[f0].alive || faces_[f0].out.empty()) continue;
      const uint32_t eye = faces_[f0].far;
      ++stamp_;
      visible.clear();
      horizon.clear();
      visible.push_back(f0);
      faces_[f0].stamp = stamp_;
      faces_[f0].visible = 1;
      // Depth-first search: visiting the edges of each visible face in order makes the
      // horizon come out as a cycle; it is still checked below.
      for (size_t k = 0; k < visible.size(); ++k) {
        const uint32_t fi = visible[k];
        for (int i = 0; i < 3; ++i) {
          const uint32_t h = faces_[fi].n[i];
          Face& fh = faces_[h];
          if (fh.stamp != stamp_) {
            fh.stamp = stamp_;
            fh.visible = orient(fh, eye) > 0 ? 1 : 0;
            if (fh.visible) visible.push_back(h);
          }
          if (!fh.visible) horizon.emplace_back(fi, i);
        }
      }
      // The horizon must be one simple cycle: every vertex starts exactly one horizon
      // edge and ends exactly one. Exact signs guarantee it; naive ones may not, and
      // then we stop here, leaving the (consistent) hull built so far.
      // (A visible region with two boundary cycles, an annulus, passes the first test:
      // so also walk the cycle and check it has every horizon edge.)
      bool simple = !horizon.empty();
      for (size_t k = 0; k < horizon.size(); ++k) {
        const auto [fi, i] = horizon[k];
        const uint32_t u = faces_[fi].v[i], w = faces_[fi].v[(i + 1) % 3];
        if (start_.get(u) != kNo || end_.get(w) != kNo) simple = false;
        start_.set(u, uint32_t(k));
        end_.set(w, 0);
      }
      for (auto [fi, i] : horizon)
        if (end_.get(faces_[fi].v[i]) == kNo) simple = false;
      if (simple) {
        size_t len = 0;
        uint32_t k = 0;
        do {
          const auto [fi, i] = horizon[k];
          k = start_.get(faces_[fi].v[(i + 1) % 3]);
          ++len;
        } while (k != 0 && k != kNo && len <= horizon.size());
        simple = k == 0 && len == horizon.size();
      }
      if (!simple) {
        for (auto [fi, i] : horizon) {
          start_.set(faces_[fi].v[i], kNo);
          end_.set(faces_[fi].v[(i + 1) % 3], kNo);
        }
        r.inconsistent = true;
        stack_.clear();
        return;
      }
      // One new face per horizon edge u -> w, apex eye.
      fresh.clear();
      for (auto [fi, i] : horizon) {
        const uint32_t u = faces_[fi].v[i], w = faces_[fi].v[(i + 1) % 3];
        const uint32_t h = faces_[fi].n[i];
        const uint32_t nf = new_face(u, w, eye);
        faces_[nf].n[0] = h;
        Face& fh = faces_[h];
        for (int j = 0; j < 3; ++j)
          if (fh.n[j] == fi && fh.v[j] == w) fh.n[j] = nf;
        start_.set(u, nf);
        end_.set(w, nf);
        fresh.push_back(nf);
      }
      for (uint32_t nf : fresh) {
        Face& f = faces_[nf];
        f.n[1] = start_.get(f.v[1]);
        f.n[2] = end_.get(f.v[0]);
      }
      for (uint32_t nf : fresh) {
        start_.set(faces_[nf].v[0], kNo);
        end_.set(faces_[nf].v[1], kNo);
      }
      // Gather the conflict points of the faces that disappear.
      pool.clear();
      for (uint32_t fi : visible) {
        Face& f = faces_[fi];
        for (const Conflict& c : f.out)
          if (c.id != eye) pool.push_back(c);
        f.out.clear();
        f.alive = false;
        free_.push_back(fi);
      }
      ++r.iterations;
      for (const Conflict& c : pool) {
        for (uint32_t nf : fresh) {
          double d;
          if (orient(faces_[nf], c, &d) > 0) {
            add_conflict(nf, c, d);
            break;
          }
        }
      }
      for (uint32_t nf : fresh)
        if (!faces_[nf].out.empty()) stack_.push_back(nf);
    }
  }

  void collect(Result& r) {
    std::vector<uint32_t> remap(faces_.size(), kNo);
    uint32_t k = 0;
    for (uint32_t i = 0; i < faces_.size(); ++i)
      if (faces_[i].alive) remap[i] = k++;
    r.tris.v.reserve(k);
    r.tris.nbr.reserve(k);
    for (uint32_t i = 0; i < faces_.size(); ++i) {
      const Face& f = faces_[i];
      if (!f.alive) continue;
      r.tris.v.push_back(f.v);
      r.tris.nbr.push_back({remap[f.n[0]], remap[f.n[1]], remap[f.n[2]]});
    }
  }

  const Geo& g_;
  uint64_t seed_;
  std::vector<Face> faces_;
  std::vector<uint32_t> free_, stack_;
  VertexMap start_, end_;  // horizon vertex -> its outgoing / incoming new face
  uint32_t stamp_ = 0;
  size_t tests_ = 0;
};

}  // namespace slv::algo::quickhull
