// The quad-edge algebra and the Guibas-Stolfi operators on hand-built edges.
#include <gtest/gtest.h>

#include <algorithm>

#include "quadedge/builder.h"
#include "quadedge/checks.h"
#include "quadedge/mesh_access.h"
#include "quadedge/traverse.h"
#include "shapes.h"

namespace slv::qe {
namespace {

TEST(Algebra, RotSymIdentities) {
  for (QEdge e = 0; e < 64; ++e) {
    EXPECT_EQ(rot(rot(rot(rot(e)))), e);
    EXPECT_EQ(sym(e), rot(rot(e)));
    EXPECT_EQ(invrot(e), rot(rot(rot(e))));
    EXPECT_EQ(invrot(rot(e)), e);
    EXPECT_EQ(edge_of(rot(e)), edge_of(e));
    EXPECT_NE(is_primal(e), is_primal(rot(e)));
  }
}

TEST(Algebra, MakeEdgeIsALoneEdgeOnASphere) {
  Mesh m;
  const QEdge e = m.make_edge();
  EXPECT_EQ(m.onext(e), e);
  EXPECT_EQ(m.onext(sym(e)), sym(e));
  EXPECT_EQ(m.onext(rot(e)), invrot(e));
  EXPECT_EQ(m.onext(invrot(e)), rot(e));
  EXPECT_EQ(m.lnext(e), sym(e));  // one face, walked along both sides
  EXPECT_EQ(m.edge_count(), 1u);
}

TEST(Algebra, OnextOfRotRelationsHoldOnBuiltMeshes) {
  Mesh m;
  build_mesh(test::cube(), m);
  for (QEdge e = 0; e < 4 * m.edge_capacity(); ++e) {
    EXPECT_EQ(rot(m.onext(rot(m.onext(e)))), e);  // Rot Onext Rot Onext = id
    EXPECT_EQ(m.onext(m.oprev(e)), e);
    EXPECT_EQ(m.lnext(m.lprev(e)), e);
    EXPECT_EQ(m.rnext(m.rprev(e)), e);
    EXPECT_EQ(m.dnext(m.dprev(e)), e);
    EXPECT_EQ(m.onext(m.lnext(e)), sym(e));  // Lprev = Sym Onext, so Onext Lnext = Sym
  }
}

TEST(Algebra, SpliceIsItsOwnInverse) {
  Mesh m;
  build_mesh(test::octahedron(), m);
  const Mesh before = m;
  const QEdge a = primal(2), b = primal(7);
  m.splice(a, b);
  EXPECT_NE(m.onext(a), before.onext(a));
  m.splice(a, b);
  for (QEdge e = 0; e < 4 * m.edge_capacity(); ++e) EXPECT_EQ(m.onext(e), before.onext(e));
}

TEST(Algebra, SpliceJoinsAndSeparatesOrigins) {
  Mesh m;
  const QEdge a = m.make_edge(), b = m.make_edge();
  m.splice(a, b);  // a and b now share an origin ring
  EXPECT_EQ(m.onext(a), b);
  EXPECT_EQ(m.onext(b), a);
  m.splice(a, b);
  EXPECT_EQ(m.onext(a), a);
  EXPECT_EQ(m.onext(b), b);
}

// A triangle made with MakeEdge, Splice and Connect (the Guibas-Stolfi way).
TEST(Algebra, ConnectClosesATriangle) {
  Mesh m;
  const Index v0 = m.add_vertex({0, 0, 0}), v1 = m.add_vertex({1, 0, 0}), v2 = m.add_vertex({0, 1, 0});
  const QEdge a = m.make_edge(), b = m.make_edge();
  m.set_org(a, v0);
  m.set_dest(a, v1);
  m.set_org(b, v1);
  m.set_dest(b, v2);
  m.splice(sym(a), b);
  const QEdge c = m.connect(b, a);
  EXPECT_EQ(m.org(c), v2);
  EXPECT_EQ(m.dest(c), v0);
  EXPECT_EQ(m.lnext(a), b);
  EXPECT_EQ(m.lnext(b), c);
  EXPECT_EQ(m.lnext(c), a);
  EXPECT_EQ(m.edge_count(), 3u);
  // Give the two faces their labels and check the whole structure.
  const Index inside = m.add_face(false), outside = m.add_face(true);
  for (QEdge e : {a, b, c}) {
    m.set_left(e, inside);
    m.set_right(e, outside);
  }
  EXPECT_TRUE(check_mesh(m).empty()) << check_mesh(m)[0];
  EXPECT_EQ(euler_characteristic(m), 2);
  EXPECT_EQ(valence(m, v0), 2u);
  EXPECT_EQ(face_degree(m, inside), 3u);
}

TEST(Algebra, DeleteEdgeFreesTheRecordForReuse) {
  Mesh m;
  const QEdge a = m.make_edge(), b = m.make_edge();
  m.splice(a, b);
  m.delete_edge(b);
  EXPECT_EQ(m.edge_count(), 1u);
  EXPECT_FALSE(m.edge_alive(edge_of(b)));
  EXPECT_EQ(m.onext(a), a);  // detached from a's ring
  const QEdge c = m.make_edge();
  EXPECT_EQ(edge_of(c), edge_of(b));  // the freed record is reused
  EXPECT_EQ(m.edge_capacity(), 2u);
  m.delete_edge(c);
  m.delete_edge(c);  // deleting twice is harmless
  EXPECT_EQ(m.edge_count(), 1u);
  m.compact_edges();
  EXPECT_EQ(m.edge_capacity(), 1u);
  EXPECT_EQ(m.onext(primal(0)), primal(0));
}

TEST(Algebra, DeleteEdgeMergesTwoTrianglesIntoAQuad) {
  PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.add_facet({0, 1, 2});
  s.add_facet({0, 2, 3});
  Mesh m;
  build_mesh(s, m);
  const QEdge d = find_edge(m, 0, 2);
  ASSERT_NE(d, kNone);
  const Index keep = m.left(d), gone = m.right(d);
  m.delete_edge(d);
  // The caller relabels the merged face; then the mesh is a consistent single quad.
  QEdge start = m.face_edge(keep);
  ASSERT_NE(start, kNone);
  for (QEdge e : lnext_orbit(m, start)) m.set_left(e, keep);
  m.face_hole[gone] = 1;  // an unused face record: mark as hole without edges
  EXPECT_EQ(face_degree(m, keep), 4u);
  EXPECT_EQ(m.edge_count(), 4u);
  EXPECT_EQ(find_edge(m, 0, 2), kNone);
  EXPECT_EQ(m.face_edge(gone), kNone);
  EXPECT_TRUE(check_mesh(m).empty()) << check_mesh(m)[0];
  // A sector normal keyed by a quarter-edge follows it through the renumbering.
  m.normal.assign(m.vertex_count(), glm::dvec3(0, 0, 1));
  std::vector<QEdge> keys;
  for (auto [u, w] : {std::pair{0u, 1u}, {2u, 3u}, {3u, 0u}}) keys.push_back(find_edge(m, u, w));
  std::sort(keys.begin(), keys.end());
  for (QEdge q : keys) m.sector_normal.emplace_back(q, glm::dvec3(double(m.org(q)), double(m.dest(q)), 0.0));
  EXPECT_TRUE(check_mesh(m).empty()) << check_mesh(m)[0];
  m.compact_edges();
  EXPECT_TRUE(check_mesh(m).empty()) << check_mesh(m)[0];
  EXPECT_EQ(m.edge_capacity(), 4u);
  ASSERT_EQ(m.sector_normal.size(), 3u);
  bool moved = false;
  for (size_t i = 0; i < 3; ++i) {
    const auto [q, n] = m.sector_normal[i];
    EXPECT_EQ(glm::dvec3(double(m.org(q)), double(m.dest(q)), 0.0), n);
    moved |= q != keys[i];
  }
  EXPECT_TRUE(moved);  // the deleted record before them shifted some
  // check_mesh catches a broken sector_normal: unsorted, a dual or dead quarter-edge,
  // or no per-vertex normals beside it.
  Mesh bad = m;
  std::swap(bad.sector_normal[0], bad.sector_normal[1]);
  EXPECT_FALSE(check_mesh(bad).empty());
  bad = m;
  bad.sector_normal[0].first = rot(bad.sector_normal[0].first);
  EXPECT_FALSE(check_mesh(bad).empty());
  bad = m;
  bad.sector_normal.emplace_back(primal(Index(bad.edge_capacity())), glm::dvec3(0, 0, 1));
  EXPECT_FALSE(check_mesh(bad).empty());
  bad = m;
  bad.normal.clear();
  EXPECT_FALSE(check_mesh(bad).empty());
}

TEST(Algebra, SwapFlipsTheDiagonal) {
  PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.add_facet({0, 1, 2});
  s.add_facet({0, 2, 3});
  Mesh m;
  build_mesh(s, m);
  const QEdge d = find_edge(m, 0, 2);
  ASSERT_NE(d, kNone);
  m.edge_sharpness[edge_of(d)] = 3.0f;
  m.swap(d);
  EXPECT_EQ(find_edge(m, 0, 2), kNone);
  const QEdge n = find_edge(m, 1, 3) != kNone ? find_edge(m, 1, 3) : find_edge(m, 3, 1);
  ASSERT_NE(n, kNone);
  EXPECT_EQ(edge_of(n), edge_of(d));
  EXPECT_TRUE(check_mesh(m).empty()) << check_mesh(m)[0];
  for_each_facet(m, [&](Index f) { EXPECT_EQ(face_degree(m, f), 3u); });
  EXPECT_EQ(m.edge_count(), 5u);
  EXPECT_EQ(euler_characteristic(m), 2);
  m.swap(n);  // and back
  EXPECT_NE(find_edge(m, 0, 2) == kNone ? find_edge(m, 2, 0) : find_edge(m, 0, 2), kNone);
  EXPECT_TRUE(check_mesh(m).empty());
}

TEST(Algebra, SetOrgKeepsVertexEdgeValid) {
  Mesh m;
  build_mesh(test::cube(), m);
  const QEdge e = m.vertex_edge(0);
  // Re-labelling e to another vertex moves vertex 0's representative elsewhere.
  const Index v8 = m.add_vertex({5, 5, 5});
  m.set_org(e, v8);
  EXPECT_EQ(m.vertex_edge(v8), e);
  ASSERT_NE(m.vertex_edge(0), kNone);
  EXPECT_EQ(m.org(m.vertex_edge(0)), 0u);
  EXPECT_FALSE(check_mesh(m).empty());  // the ring now has two origins: detected
  m.set_org(e, 0);  // back: v8 loses its only edge and its representative with it
  EXPECT_EQ(m.vertex_edge(v8), kNone);
  EXPECT_TRUE(check_mesh(m).empty());
}

// check_mesh reports a ring that runs into a freed record rather than reading it (in
// debug builds the accessors would assert there).
TEST(Algebra, CheckMeshReportsAnOnextIntoAFreedRecord) {
  Mesh m;
  const QEdge a = m.make_edge(), c = m.make_edge(), dead = m.make_edge();
  const Index v0 = m.add_vertex({0, 0, 0}), v1 = m.add_vertex({1, 0, 0}), v2 = m.add_vertex({0, 1, 0});
  m.splice(a, c);  // one origin ring a -> c -> a
  m.set_org(a, v0);
  m.set_dest(a, v1);
  m.set_org(c, v0);
  m.set_dest(c, v2);
  m.delete_edge(dead);
  MeshAccess::onext(m)[c] = dead;  // corrupt: the walk from a goes a -> c -> freed record
  const std::vector<std::string> errs = check_mesh(m, 100);
  EXPECT_TRUE(std::any_of(errs.begin(), errs.end(), [&](const std::string& s) {
    return s == "quarter-edge " + std::to_string(c) + " (edge 1.0): Onext leaves the live edges or changes kind";
  })) << (errs.empty() ? std::string("no message") : errs[0]);
}

#ifndef NDEBUG
// The debug assertions of the accessors and operators (mesh.h, mesh.cpp).
TEST(AlgebraDeathTest, AccessorsAssertRangeAndLiveness) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  Mesh m;
  const QEdge a = m.make_edge(), b = m.make_edge();
  m.delete_edge(b);
  EXPECT_DEATH(m.onext(b), "freed record");
  EXPECT_DEATH(m.org(sym(b)), "freed record");
  EXPECT_DEATH(m.left(primal(7)), "out of range");
  EXPECT_DEATH(m.vertex_edge(0), "vertex out of range");
  EXPECT_DEATH(m.is_hole(kNone), "face out of range");
  EXPECT_DEATH(m.edge_alive(9), "out of range");
  EXPECT_EQ(m.onext(a), a);
}

TEST(AlgebraDeathTest, OperatorsAssertTheirPreconditions) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  Mesh m;
  const QEdge a = m.make_edge(), b = m.make_edge();
  EXPECT_DEATH(m.splice(a, rot(b)), "primal with a dual");
  EXPECT_DEATH(m.connect(rot(a), b), "both arguments primal");
  EXPECT_DEATH(m.swap(a), "not between two triangles");  // a lone edge
  EXPECT_DEATH(m.set_org(a, 0), "vertex that does not exist");
  EXPECT_DEATH(m.set_org(rot(a), 0), "dual quarter-edge");
  const Index f0 = m.add_face(), f1 = m.add_face();
  m.set_left(a, f0);
  m.set_left(b, f1);
  EXPECT_DEATH(m.connect(a, b), "different faces");
  m.edge_sharpness.clear();
  EXPECT_DEATH(m.make_edge(), "edge_sharpness");
}
#endif

}  // namespace
}  // namespace slv::qe
