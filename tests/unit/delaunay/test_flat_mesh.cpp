// FlatMesh (the Delaunay scratch edge structure): growth past its initial size, and
// split/join (two disjoint record ranges built apart, then used as one).
#include <gtest/gtest.h>

#include <set>

#include "algorithms/delaunay/dt_flat_mesh.h"

using slv::algo::dt::FlatMesh;
using slv::qe::QEdge;

namespace {

// A chain v0 - v1 - ... - v(k) of k edges with origins from `first`.
QEdge chain(FlatMesh& m, uint32_t first, uint32_t k) {
  QEdge prev = slv::qe::kNone, start = slv::qe::kNone;
  for (uint32_t i = 0; i < k; ++i) {
    const QEdge e = m.make_edge();
    m.set_org(e, first + i);
    m.set_dest(e, first + i + 1);
    if (prev != slv::qe::kNone) m.splice(slv::qe::sym(prev), e);
    else start = e;
    prev = e;
  }
  return start;
}

// Walks the chain from its first edge, checking origins and the ring links.
void expect_chain(const FlatMesh& m, QEdge e, uint32_t first, uint32_t k) {
  for (uint32_t i = 0; i < k; ++i) {
    ASSERT_EQ(m.org(e), first + i);
    ASSERT_EQ(m.dest(e), first + i + 1);
    ASSERT_EQ(m.oprev(m.onext(e)), e);
    if (i + 1 < k) e = m.onext(slv::qe::sym(e));  // the next edge leaves dest(e)
  }
}

}  // namespace

TEST(FlatMesh, GrowsPastItsInitialSizeKeepingEdges) {
  FlatMesh m(16);
  const QEdge e = chain(m, 100, 1000);
  EXPECT_EQ(m.live_edges(), 1000u);
  EXPECT_GE(m.edge_capacity(), 1000u);
  expect_chain(m, e, 100, 1000);
}

TEST(FlatMesh, SplitPartsUseDisjointRecordsAndJoinReusesBothFreeLists) {
  FlatMesh m(1000);
  FlatMesh part;
  m.split(part, 400);
  const QEdge a = chain(m, 0, 300);
  const QEdge b = chain(part, 1000, 500);
  std::set<uint32_t> left, right;
  for (QEdge e = a, i = 0; i < 300; ++i, e = m.onext(slv::qe::sym(e))) left.insert(slv::qe::edge_of(e));
  for (QEdge e = b, i = 0; i < 500; ++i, e = part.onext(slv::qe::sym(e))) right.insert(slv::qe::edge_of(e));
  EXPECT_LT(*left.rbegin(), 400u);
  EXPECT_GE(*right.begin(), 400u);
  // Delete the last edge of each chain: one free record in each range.
  QEdge la = a, lb = b;
  for (int i = 0; i < 299; ++i) la = m.onext(slv::qe::sym(la));
  for (int i = 0; i < 499; ++i) lb = part.onext(slv::qe::sym(lb));
  m.delete_edge(la);
  part.delete_edge(lb);
  m.join(part);
  EXPECT_EQ(m.live_edges(), 798u);
  EXPECT_EQ(part.live_edges(), 0u);
  // Every edge below edge_capacity() is alive or dead; the unused records between
  // the ranges are dead.
  size_t alive = 0;
  for (uint32_t ed = 0; ed < m.edge_capacity(); ++ed) alive += m.edge_alive(ed);
  EXPECT_EQ(alive, 798u);
  for (uint32_t ed = 300; ed < 400; ++ed) EXPECT_FALSE(m.edge_alive(ed)) << ed;
  // The two freed records come back first, then the unused ones of both ranges.
  const uint32_t f1 = slv::qe::edge_of(m.make_edge()), f2 = slv::qe::edge_of(m.make_edge());
  EXPECT_EQ(std::set<uint32_t>({f1, f2}),
            std::set<uint32_t>({slv::qe::edge_of(la), slv::qe::edge_of(lb)}));
  std::set<uint32_t> fresh;
  for (int i = 0; i < 1000 - 800; ++i) fresh.insert(slv::qe::edge_of(m.make_edge()));
  EXPECT_EQ(fresh.size(), 200u);
  for (uint32_t ed : fresh) EXPECT_TRUE(!left.count(ed) && !right.count(ed)) << ed;
  expect_chain(m, a, 0, 299);
  expect_chain(m, b, 1000, 499);
}
