// Every Delaunay type at both robust accuracies on random, clustered, integer-grid
// (maximally cocircular), cocircular, collinear, duplicate-heavy and tiny inputs:
//  - the mesh passes check_mesh; every facet is a counter-clockwise triangle;
//  - 2n - h - 2 triangles (n distinct points, h on the hull boundary, computed here
//    with CGAL) whose areas add up to the hull's area;
//  - every interior edge is locally Delaunay (CGAL's exact incircle);
//  - in general position the edge set equals CGAL's Delaunay_triangulation_2.
// CGAL is the oracle only; this is its one translation unit in the test.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "algorithms/delaunay/delaunay.h"
#include "quadedge/checks.h"
#include "util/parallel.h"

using slv::geom::Accuracy;
using slv::algo::DelaunayResult;
using slv::algo::DelaunayType;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Pt = K::Point_2;

namespace {

Pt P(const glm::dvec2& p) { return Pt(p.x, p.y); }

std::vector<glm::dvec2> random_pts(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<glm::dvec2> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  return p;
}

std::vector<glm::dvec2> clustered(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 0.01);
  std::vector<glm::dvec2> centres(5);
  for (auto& c : centres) c = {u(rng), u(rng)};
  std::vector<glm::dvec2> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = centres[i % 5] + glm::dvec2{g(rng), g(rng)};
  return p;
}

std::vector<glm::dvec2> grid(int w, int h) {
  std::vector<glm::dvec2> p;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) p.push_back({double(x), double(y)});
  return p;
}

std::vector<glm::dvec2> cocircular() {
  // Integer points on the circle of radius 5: exactly cocircular.
  return {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0}, {-4, -3},
          {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
}

std::vector<glm::dvec2> collinear(size_t n) {
  std::vector<glm::dvec2> p;
  for (size_t i = 0; i < n; ++i) p.push_back({0.5 + 0.25 * double((i * 7) % n), 1.0 + 0.5 * double((i * 7) % n)});
  return p;
}

std::vector<glm::dvec2> duplicates(uint32_t seed) {
  auto base = random_pts(60, seed);
  std::vector<glm::dvec2> p;
  for (int k = 0; k < 5; ++k) p.insert(p.end(), base.begin(), base.end());
  std::mt19937 rng(seed);
  std::shuffle(p.begin(), p.end(), rng);
  return p;
}

// Distinct points on the hull boundary (corners and points on hull edges).
size_t hull_boundary_count(const std::vector<Pt>& d) {
  std::vector<Pt> h;
  CGAL::convex_hull_2(d.begin(), d.end(), std::back_inserter(h));
  if (h.size() < 3) return d.size();
  size_t count = 0;
  for (const Pt& p : d) {
    for (size_t i = 0; i < h.size(); ++i) {
      const Pt &a = h[i], &b = h[(i + 1) % h.size()];
      if (p == a || (CGAL::collinear(a, b, p) && CGAL::collinear_are_ordered_along_line(a, p, b))) {
        ++count;
        break;
      }
    }
  }
  return count;
}

double hull_area(const std::vector<Pt>& d) {
  std::vector<Pt> h;
  CGAL::convex_hull_2(d.begin(), d.end(), std::back_inserter(h));
  double a = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const Pt &p = h[i], &q = h[(i + 1) % h.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

using EdgeSet = std::set<std::pair<std::pair<double, double>, std::pair<double, double>>>;

EdgeSet mesh_edges(const slv::qe::Mesh& m) {
  EdgeSet s;
  for (slv::qe::Index ed = 0; ed < m.edge_capacity(); ++ed) {
    if (!m.edge_alive(ed)) continue;
    const auto &a = m.position[m.org(slv::qe::primal(ed))], &b = m.position[m.dest(slv::qe::primal(ed))];
    auto pa = std::make_pair(a.x, a.y), pb = std::make_pair(b.x, b.y);
    s.insert(pa < pb ? std::make_pair(pa, pb) : std::make_pair(pb, pa));
  }
  return s;
}

EdgeSet cgal_edges(const std::vector<glm::dvec2>& pts) {
  std::vector<Pt> q;
  for (auto& p : pts) q.push_back(P(p));
  CGAL::Delaunay_triangulation_2<K> dt(q.begin(), q.end());
  EdgeSet s;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const Pt a = e->first->vertex(dt.cw(e->second))->point();
    const Pt b = e->first->vertex(dt.ccw(e->second))->point();
    auto pa = std::make_pair(a.x(), a.y()), pb = std::make_pair(b.x(), b.y());
    s.insert(pa < pb ? std::make_pair(pa, pb) : std::make_pair(pb, pa));
  }
  return s;
}

// The full set of checks of a robust result.
void expect_delaunay(const std::vector<glm::dvec2>& pts, const slv::qe::Mesh& m,
                     const DelaunayResult& r) {
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.inconsistent);
  ASSERT_EQ(m.vertex_count(), pts.size());
  const auto problems = slv::qe::check_mesh(m);
  ASSERT_TRUE(problems.empty()) << problems.front();
  std::set<std::pair<double, double>> seen;
  std::vector<Pt> distinct;
  for (size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(m.position[i].x, pts[i].x);
    EXPECT_EQ(m.position[i].y, pts[i].y);
    const uint32_t rep = r.representative[i];
    EXPECT_EQ(pts[rep], pts[i]);
    EXPECT_LE(rep, i);
    if (seen.insert({pts[i].x, pts[i].y}).second) {
      distinct.push_back(P(pts[i]));
      EXPECT_EQ(rep, i) << "first copy represents itself";
    } else {
      EXPECT_EQ(m.vertex_edge(i), slv::qe::kNone) << "a merged duplicate has no edges";
    }
  }
  const size_t n = distinct.size();
  // Collinear / tiny: a chain, no triangles.
  std::vector<Pt> h;
  CGAL::convex_hull_2(distinct.begin(), distinct.end(), std::back_inserter(h));
  if (h.size() < 3) {
    EXPECT_EQ(m.facet_count(), 0u);
    EXPECT_EQ(m.edge_count(), n > 0 ? n - 1 : 0);
    return;
  }
  const size_t hb = hull_boundary_count(distinct);
  EXPECT_EQ(m.facet_count(), 2 * n - hb - 2);
  double area = 0;
  for (size_t f = 0; f < m.face_count(); ++f) {
    if (m.is_hole(f)) continue;
    const auto e = m.face_edge(f);
    ASSERT_EQ(m.lnext(m.lnext(m.lnext(e))), e) << "facet is not a triangle";
    const auto &a = m.position[m.org(e)], &b = m.position[m.dest(e)],
               &c = m.position[m.dest(m.lnext(e))];
    EXPECT_EQ(CGAL::orientation(Pt(a.x, a.y), Pt(b.x, b.y), Pt(c.x, c.y)), CGAL::LEFT_TURN);
    area += ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
  }
  EXPECT_NEAR(area, hull_area(distinct), 1e-9 * std::abs(hull_area(distinct)));
  size_t bad = 0;
  for (slv::qe::Index ed = 0; ed < m.edge_capacity(); ++ed) {
    if (!m.edge_alive(ed) || m.is_boundary_edge(ed)) continue;
    const auto e = slv::qe::primal(ed);
    const auto &a = m.position[m.org(e)], &b = m.position[m.dest(e)];
    const auto &c = m.position[m.dest(m.lnext(e))], &d = m.position[m.dest(m.lnext(slv::qe::sym(e)))];
    bad += CGAL::side_of_oriented_circle(Pt(a.x, a.y), Pt(b.x, b.y), Pt(c.x, c.y), Pt(d.x, d.y)) ==
           CGAL::ON_POSITIVE_SIDE;
  }
  EXPECT_EQ(bad, 0u) << "edges that are not locally Delaunay";
}

const DelaunayType kTypes[] = {DelaunayType::Incremental, DelaunayType::IncrementalSlow,
                               DelaunayType::IncrementalNoBound, DelaunayType::DivideAndConquer,
                               DelaunayType::DivideAndConquerAlternating, DelaunayType::ConvexHull};

struct Case {
  DelaunayType type;
  Accuracy acc;
  bool randomize;
};

std::string name(const ::testing::TestParamInfo<Case>& i) {
  return std::string(slv::algo::to_string(i.param.type)) +
         (i.param.acc == Accuracy::Exact ? "_EXACT" : "_FLOAT") + (i.param.randomize ? "_random" : "");
}

std::vector<Case> all_cases() {
  std::vector<Case> c;
  for (auto t : kTypes)
    for (auto a : {Accuracy::Float, Accuracy::Exact})
      for (bool r : {false, true}) c.push_back({t, a, r});
  return c;
}

}  // namespace

class DelaunayAll : public ::testing::TestWithParam<Case> {
 protected:
  void run(const std::vector<glm::dvec2>& pts, bool compare_cgal = false) {
    slv::qe::Mesh m;
    const Case c = GetParam();
    DelaunayResult r = slv::algo::delaunay(pts, c.type, c.acc, c.randomize, m);
    expect_delaunay(pts, m, r);
    if (compare_cgal) {
      EXPECT_EQ(mesh_edges(m), cgal_edges(pts));
      EXPECT_EQ(r.stats.fallbacks, 0u);
    }
  }
};

TEST_P(DelaunayAll, RandomEqualsCgal) { run(random_pts(400, 1), true); }
TEST_P(DelaunayAll, ClusteredEqualsCgal) { run(clustered(400, 2), true); }
TEST_P(DelaunayAll, IntegerGrid) { run(grid(17, 13)); }
TEST_P(DelaunayAll, Cocircular) { run(cocircular()); }
TEST_P(DelaunayAll, CocircularPlusCentre) {
  auto p = cocircular();
  p.push_back({0, 0});
  run(p);
}
TEST_P(DelaunayAll, Collinear) { run(collinear(40)); }
TEST_P(DelaunayAll, CollinearPlusOne) {
  auto p = collinear(30);
  p.insert(p.begin() + 10, glm::dvec2{3, 0});
  run(p);
  // Many collinear points: a bounded incremental build then leaves a dangling chain of
  // hull edges that its pocket fill did not see (it kept 94 of 99 triangles here, 294
  // of 999 with 1000 points) - now detected by the edge count and rebuilt unbounded.
  for (size_t n : {100, 400}) {
    auto q = collinear(n);
    q.push_back({3, 0});
    run(q);
  }
}
TEST_P(DelaunayAll, DuplicateHeavy) { run(duplicates(3), true); }
TEST_P(DelaunayAll, Tiny) {
  run({});
  run({{1, 2}});
  run({{1, 2}, {1, 2}});
  run({{1, 2}, {3, 4}});
  run({{0, 0}, {1, 0}, {0, 1}});
  run({{0, 0}, {0, 1}, {1, 0}});
  run({{0, 0}, {1, 1}, {2, 2}});
  run({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
}
TEST_P(DelaunayAll, HullWithCollinearSides) {
  // A square's boundary sampled densely plus interior grid points.
  std::vector<glm::dvec2> p;
  for (int i = 0; i <= 10; ++i) {
    p.push_back({double(i), 0});
    p.push_back({double(i), 10});
    p.push_back({0, double(i)});
    p.push_back({10, double(i)});
  }
  auto r = random_pts(50, 9);
  for (auto& q : r) p.push_back(q * 4.0 + glm::dvec2{5, 5});
  run(p);
}

INSTANTIATE_TEST_SUITE_P(Types, DelaunayAll, ::testing::ValuesIn(all_cases()), name);

TEST(DelaunayEdgeCases, NaiveOnDegenerateInputTerminates) {
  // Nearly collinear and nearly cocircular points at ulp scale: the naive predicates
  // contradict each other; every type must finish with a consistent mesh.
  std::vector<glm::dvec2> p;
  for (int i = 0; i < 200; ++i) {
    double x = 0.5 + i * 1e-15, y = 0.5 + i * 1e-15;
    x = std::nextafter(x, (i % 3) ? 1.0 : 0.0);
    p.push_back({x, y});
  }
  auto g = grid(12, 12);
  for (auto& q : g) p.push_back(q * 0.1 + glm::dvec2{1e-17, 0});
  for (auto t : kTypes) {
    slv::qe::Mesh m;
    auto r = slv::algo::delaunay(p, t, Accuracy::FloatNaive, true, m);
    EXPECT_TRUE(r.ok);
    EXPECT_TRUE(slv::qe::check_mesh(m).empty()) << slv::algo::to_string(t);
  }
}

TEST(DelaunayEdgeCases, NonFiniteIsAnError) {
  slv::qe::Mesh m;
  auto r = slv::algo::delaunay({{0, 0}, {INFINITY, 1}, {1, 0}}, DelaunayType::DivideAndConquer,
                                Accuracy::Float, false, m);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.errors.empty());
}

TEST(DelaunayEdgeCases, RandomDegenerateMixesAllTypes) {
  // Small random sets on a 6x6 integer grid: duplicates, collinear runs and
  // cocircular quadruples in every combination. Every type must give a valid
  // Delaunay triangulation (same checks as above) on every one of them.
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> c(0, 5), n(1, 24);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<glm::dvec2> p(n(rng));
    for (auto& q : p) q = {double(c(rng)), double(c(rng))};
    for (auto t : kTypes) {
      for (bool r : {false, true}) {
        slv::qe::Mesh m;
        auto res = slv::algo::delaunay(p, t, Accuracy::Float, r, m);
        SCOPED_TRACE(std::string(slv::algo::to_string(t)) + " trial " + std::to_string(trial));
        expect_delaunay(p, m, res);
        EXPECT_EQ(res.stats.fallbacks, 0u);
      }
    }
  }
}

TEST(DelaunayEdgeCases, DivideAndConquerFacesEqualRebuildFaces) {
  // Divide and conquer writes its faces itself (FlatMesh::write_to): they must be
  // exactly those of rebuild_faces over the same edges (same order, same holes).
  std::vector<glm::dvec2> grid_pts;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) grid_pts.push_back({double(x), double(y)});
  for (const auto& pts : {random_pts(3000, 9), grid_pts, clustered(2000, 4)}) {
    for (auto t : {DelaunayType::DivideAndConquer, DelaunayType::DivideAndConquerAlternating}) {
      slv::qe::Mesh m;
      slv::algo::delaunay(pts, t, Accuracy::Float, false, m);
      slv::qe::Mesh r = m;
      r.rebuild_faces([&](slv::qe::QEdge e) {
        const auto e1 = r.lnext(e), e2 = r.lnext(e1);
        if (r.lnext(e2) != e) return true;
        const auto &a = r.position[r.org(e)], &b = r.position[r.dest(e)], &c = r.position[r.dest(e1)];
        return CGAL::orientation(Pt(a.x, a.y), Pt(b.x, b.y), Pt(c.x, c.y)) != CGAL::LEFT_TURN;
      });
      ASSERT_EQ(m.face_count(), r.face_count());
      EXPECT_EQ(m.face_hole, r.face_hole);
      size_t differ = 0;
      for (slv::qe::Index ed = 0; ed < m.edge_capacity(); ++ed)
        for (slv::qe::QEdge e : {slv::qe::primal(ed), slv::qe::sym(slv::qe::primal(ed))})
          differ += m.left(e) != r.left(e) || m.right(e) != r.right(e);
      for (size_t f = 0; f < m.face_count(); ++f) differ += m.face_edge(f) != r.face_edge(f);
      EXPECT_EQ(differ, 0u) << slv::algo::to_string(t);
    }
  }
}

namespace {

// Restores util::second_thread_allowed() when a test ends (also on a failed ASSERT).
struct ThreadSwitch {
  bool saved = slv::util::second_thread_allowed();
  ~ThreadSwitch() { slv::util::second_thread_allowed() = saved; }
};

// Every edge's origin and destination by edge index: equal only for the same
// triangulation written in the same order.
std::vector<std::pair<slv::qe::Index, slv::qe::Index>> edges_in_order(const slv::qe::Mesh& m) {
  std::vector<std::pair<slv::qe::Index, slv::qe::Index>> v;
  for (slv::qe::Index ed = 0; ed < m.edge_capacity(); ++ed)
    if (m.edge_alive(ed)) v.push_back({m.org(slv::qe::primal(ed)), m.dest(slv::qe::primal(ed))});
  return v;
}

}  // namespace

// From 8192 distinct points on (kTwoThreadPoints, dt_internal.h) divide and
// conquer builds the two halves of its top-level cut in separate record ranges, by
// two threads when util::second_thread_allowed(), and merges them on one. With one
// thread or two the result must be the same mesh (edge for edge, in order) and a
// valid Delaunay triangulation (triangle count 2n - h - 2 and hull area: fails if a
// half is dropped; every edge locally Delaunay: fails if the halves are mis-merged).
// Cross-checks that do not share the split: in general position the edge set is
// CGAL's; on small-integer input FLOAT_NAIVE (never split) has exact signs, so its
// edges are those of the unsplit algorithm, which the split one must reproduce.
// The incremental type shares the two-thread steps around the algorithm (the sort
// beside the vertices, FlatMesh::write_to): it is checked the same way.
TEST(DelaunayTwoThreads, SplitBuildEqualsOneThreadAndUnsplit) {
  ThreadSwitch restore;
  struct Input {
    std::string name;
    std::vector<glm::dvec2> pts;
    bool general, integer;
  };
  std::vector<Input> inputs;
  inputs.push_back({"random 60000", random_pts(60000, 21), true, false});
  inputs.push_back({"clustered 40000", clustered(40000, 22), true, false});
  inputs.push_back({"grid 160x130", grid(160, 130), false, true});
  inputs.push_back({"collinear 20000", collinear(20000), false, true});
  {
    auto p = collinear(20000);
    p.push_back({3, 0});  // off the line: a fan of 20000 thin triangles
    inputs.push_back({"collinear 20000 plus one", p, false, true});
  }
  {
    std::mt19937 rng(23);
    std::uniform_int_distribution<int> c(0, 199);
    std::vector<glm::dvec2> p(60000);  // ~31000 distinct of 40000 cells, many repeated
    for (auto& q : p) q = {double(c(rng)), double(c(rng))};
    inputs.push_back({"integer duplicates 60000", p, false, true});
  }
  for (const Input& in : inputs) {
    for (auto t : {DelaunayType::DivideAndConquer, DelaunayType::DivideAndConquerAlternating,
                   DelaunayType::Incremental}) {
      SCOPED_TRACE(in.name + " " + slv::algo::to_string(t));
      const bool dc = t != DelaunayType::Incremental;
      slv::qe::Mesh one, two;
      slv::util::second_thread_allowed() = false;
      const DelaunayResult r1 = slv::algo::delaunay(in.pts, t, Accuracy::Float, false, one);
      slv::util::second_thread_allowed() = true;
      const DelaunayResult r2 = slv::algo::delaunay(in.pts, t, Accuracy::Float, false, two);
      ASSERT_GE(r1.stats.distinct_points, 8192u) << "too small to be split";
      EXPECT_FALSE(r1.stats.two_threads);
      EXPECT_EQ(r2.stats.two_threads, dc) << "the second thread did not build a half";
      expect_delaunay(in.pts, two, r2);
      EXPECT_TRUE(edges_in_order(one) == edges_in_order(two)) << "one thread and two differ";
      EXPECT_EQ(one.face_hole, two.face_hole);
      EXPECT_EQ(r1.stats.triangles, r2.stats.triangles);
      size_t differ = one.edge_capacity() != two.edge_capacity();
      for (slv::qe::Index ed = 0; differ == 0 && ed < one.edge_capacity(); ++ed)
        for (slv::qe::QEdge e : {slv::qe::primal(ed), slv::qe::sym(slv::qe::primal(ed))})
          differ += one.left(e) != two.left(e) || one.onext(e) != two.onext(e);
      for (size_t f = 0; differ == 0 && f < one.face_count(); ++f)
        differ += one.face_edge(f) != two.face_edge(f);
      for (size_t v = 0; differ == 0 && v < one.vertex_count(); ++v)
        differ += one.vertex_edge(v) != two.vertex_edge(v);
      EXPECT_EQ(differ, 0u) << "rings, faces or vertex edges differ";
      const EdgeSet e2 = mesh_edges(two);
      if (in.general) {
        EXPECT_TRUE(e2 == cgal_edges(in.pts)) << "not CGAL's triangulation";
      }
      if (in.integer) {
        slv::qe::Mesh unsplit;
        slv::algo::delaunay(in.pts, t, Accuracy::FloatNaive, false, unsplit);
        EXPECT_TRUE(e2 == mesh_edges(unsplit)) << "the split build differs from the unsplit one";
      }
    }
  }
}
