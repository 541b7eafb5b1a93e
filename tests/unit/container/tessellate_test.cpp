// Tessellation into MeshBuffers and its position-only update.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "draw/tessellate.h"
#include "quadedge/checks.h"
#include "pieces.h"
#include "util/parallel.h"

namespace slv::draw {
using namespace slv::algo;  // merge_pieces, the container algorithms
namespace {

qe::Mesh unit_cube(std::vector<qe::EdgeTag> tags = {}) {
  qe::PolygonSoup s;
  s.edge_tags = std::move(tags);
  for (int i = 0; i < 8; ++i) s.positions.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  s.add_facet({0, 2, 3, 1});
  s.add_facet({4, 5, 7, 6});
  s.add_facet({0, 1, 5, 4});
  s.add_facet({2, 6, 7, 3});
  s.add_facet({0, 4, 6, 2});
  s.add_facet({1, 3, 7, 5});
  qe::Mesh m;
  qe::build_mesh(s, m);
  return m;
}

TEST(Tessellate, CubeTrianglesNormalsEdgesBox) {
  const qe::Mesh m = unit_cube();
  MeshBuffers b;
  Tessellator t;
  t.build(m, b);
  EXPECT_NE(b.id, 0u);
  EXPECT_EQ(b.topology_version, 1u);
  EXPECT_EQ(b.geometry_version, 1u);
  EXPECT_EQ(b.positions.size(), 8u);
  EXPECT_EQ(b.triangles.size(), 36u);
  EXPECT_EQ(b.edges.size(), 24u);
  EXPECT_TRUE(b.batches.empty());
  EXPECT_EQ(b.bbox_min, glm::vec3(0.0f));
  EXPECT_EQ(b.bbox_max, glm::vec3(1.0f));
  // Every triangle faces outward: its normal points away from the centre.
  for (size_t i = 0; i < b.triangles.size(); i += 3) {
    const glm::vec3 a = b.positions[b.triangles[i]], c = b.positions[b.triangles[i + 1]], d = b.positions[b.triangles[i + 2]];
    EXPECT_GT(glm::dot(glm::cross(c - a, d - a), (a + c + d) / 3.0f - glm::vec3(0.5f)), 0.0f);
  }
  // Angle weighting: three right angles at each corner, so the normal is the diagonal.
  for (size_t v = 0; v < 8; ++v) {
    const glm::vec3 expect = glm::normalize(b.positions[v] - glm::vec3(0.5f));
    EXPECT_NEAR(glm::dot(b.normals[v], expect), 1.0f, 1e-6f) << v;
  }
}

TEST(Tessellate, AngleWeightingIgnoresHowFacetsAreSplit) {
  // A flat fan of three triangles of very different sizes around vertex 0: whatever
  // the weights, every normal of a planar patch must be its plane's normal.
  qe::PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5, 1, 0}, {0, 1, 0}};
  s.add_facet({0, 1, 2});
  s.add_facet({0, 2, 3});
  s.add_facet({0, 3, 4});
  qe::Mesh m;
  qe::build_mesh(s, m);
  MeshBuffers b;
  tessellate(m, b);
  for (const glm::vec3& n : b.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(Tessellate, AngleWeightsFollowTheCornerAngles) {
  // Vertex 0 is shared by a right angle in the xy-plane (normal +z) and a 45 degree
  // corner in the xz-plane (normal +y): the normal leans 2:1 towards +z.
  qe::PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 1}};
  s.add_facet({0, 1, 2});  // right angle at 0, normal +z
  s.add_facet({0, 3, 1});  // 45 degrees at 0, normal +y
  qe::Mesh m;
  qe::build_mesh(s, m);
  MeshBuffers b;
  tessellate(m, b);
  const glm::vec3 want = glm::normalize(glm::vec3(0, 0.25f, 0.5f));
  EXPECT_NEAR(glm::dot(b.normals[0], want), 1.0f, 1e-6f);
  EXPECT_NEAR(b.normals[0].z / b.normals[0].y, 2.0f, 1e-3f);  // within the acos approximation
  EXPECT_NEAR(b.normals[0].x, 0.0f, 1e-7f);
}

TEST(Tessellate, BatchesBySurface) {
  qe::Mesh m = unit_cube();
  m.face_surface = {2, 1, 2, 1, 0, 2};
  MeshBuffers b;
  tessellate(m, b);
  ASSERT_EQ(b.batches.size(), 3u);
  EXPECT_EQ(b.batches[0].surface, 0);
  EXPECT_EQ(b.batches[0].triangle_count, 2u);
  EXPECT_EQ(b.batches[1].surface, 1);
  EXPECT_EQ(b.batches[1].first_triangle, 2u);
  EXPECT_EQ(b.batches[1].triangle_count, 4u);
  EXPECT_EQ(b.batches[2].surface, 2);
  EXPECT_EQ(b.batches[2].first_triangle, 6u);
  EXPECT_EQ(b.batches[2].triangle_count, 6u);
}

TEST(Tessellate, GivenNormalsAreUsed) {
  qe::Mesh m = unit_cube();
  m.normal.assign(8, glm::dvec3(0, 1, 0));
  MeshBuffers b;
  tessellate(m, b);
  for (const glm::vec3& n : b.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

TEST(Tessellate, PositionUpdateKeepsIndices) {
  qe::Mesh m = unit_cube();
  MeshBuffers b;
  Tessellator t;
  t.build(m, b);
  const auto tris = b.triangles;
  for (auto& p : m.position) p = p * 2.0 + glm::dvec3(1, 0, 0);
  ASSERT_TRUE(t.update_positions(m, b));
  EXPECT_EQ(b.topology_version, 1u);
  EXPECT_EQ(b.geometry_version, 2u);
  EXPECT_EQ(b.triangles, tris);
  EXPECT_EQ(b.bbox_min, glm::vec3(1, 0, 0));
  EXPECT_EQ(b.bbox_max, glm::vec3(3, 2, 2));
  EXPECT_EQ(b.positions[7], glm::vec3(3, 2, 2));
  m.add_vertex({9, 9, 9});
  EXPECT_FALSE(t.update_positions(m, b));  // topology changed: caller must build
  EXPECT_EQ(b.geometry_version, 2u);
}

TEST(Tessellate, BoundaryAndEdgeSegments) {
  const qe::PolygonSoup sq = test::square();
  qe::Mesh open;
  merge_pieces(test::cube_pieces(sq, 0), 0.0, open);
  const auto bs = boundary_segments(open);
  ASSERT_EQ(bs.size(), 8u);
  for (const glm::vec3& p : bs) EXPECT_NEAR(p.z, 0.5f, 1e-6f);  // the rim of the missing top
  EXPECT_EQ(edge_segments(open).size(), 24u);
  EXPECT_TRUE(boundary_segments(unit_cube()).empty());
}

TEST(Tessellate, EmptyMesh) {
  qe::Mesh m;
  MeshBuffers b;
  tessellate(m, b);
  EXPECT_TRUE(b.triangles.empty());
  EXPECT_EQ(b.bbox_min, glm::vec3(0.0f));
}

// Above 50k facets the normal sums and the normalisation split between two threads;
// the normals must be those of one thread (float summation order aside). A torus: a
// vertex whose sum lost the other thread's half would lean by several degrees.
TEST(Tessellate, TwoThreadNormalsMatchOneThread) {
  qe::PolygonSoup s;
  const int nu = 300, nv = 200;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      s.positions.push_back({(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  auto id = [&](int i, int j) { return uint32_t((j % nv) * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  qe::Mesh m;
  qe::build_mesh(s, m);
  bool& allowed = util::second_thread_allowed();
  const bool saved = allowed;
  MeshBuffers one, two;
  allowed = false;
  Tessellator().build(m, one);
  allowed = true;
  Tessellator t;
  t.build(m, two);
  for (auto& p : m.position) p *= 1.5;  // and the position-only path
  ASSERT_TRUE(t.update_positions(m, two));
  allowed = saved;
  ASSERT_EQ(one.normals.size(), two.normals.size());
  float worst = 0;
  for (size_t v = 0; v < one.normals.size(); ++v)
    worst = std::max(worst, glm::length(one.normals[v] - two.normals[v]));
  EXPECT_LT(worst, 1e-5f);
}

// ---- sharp edges shaded sharp ------------------------------------------------------

// Every triangle's three output vertices carry its own facet normal (a cube whose 12
// edges are all creases: every corner splits into three sectors, one per face).
TEST(Tessellate, SharpCubeSplitsEveryCornerIntoThree) {
  std::vector<qe::EdgeTag> tags;
  for (uint32_t a = 0; a < 8; ++a)
    for (uint32_t bit : {1u, 2u, 4u})
      if (!(a & bit)) tags.push_back({a, a | bit, 10.0f});
  ASSERT_EQ(tags.size(), 12u);
  const qe::Mesh m = unit_cube(tags);
  MeshBuffers b;
  tessellate(m, b);
  ASSERT_EQ(b.positions.size(), 24u);
  ASSERT_EQ(b.normals.size(), 24u);
  EXPECT_EQ(b.triangles.size(), 36u);
  EXPECT_EQ(b.edges.size(), 24u);
  for (uint32_t i : b.edges) EXPECT_LT(i, 8u);  // edges keep the mesh's vertices
  for (size_t i = 0; i < b.triangles.size(); i += 3) {
    const glm::vec3 a = b.positions[b.triangles[i]], c = b.positions[b.triangles[i + 1]], d = b.positions[b.triangles[i + 2]];
    const glm::vec3 fn = glm::normalize(glm::cross(c - a, d - a));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::length(b.normals[b.triangles[i + k]] - fn), 0.0f, 1e-6f);
  }
  for (size_t k = 8; k < 24; ++k) {  // every copy sits on a cube corner
    bool corner = false;
    for (size_t v = 0; v < 8; ++v) corner |= b.positions[k] == b.positions[v];
    EXPECT_TRUE(corner) << k;
  }
}

// A crease loop around the top face: its four vertices split in two (top, sides);
// the others and a dart (one sharp edge) stay whole.
TEST(Tessellate, CreaseLoopSplitsInTwoSectors) {
  const qe::Mesh m = unit_cube({{4, 5, 10.0f}, {5, 7, 10.0f}, {7, 6, 0.5f}, {6, 4, 2.0f}});  // semi-sharp counts
  MeshBuffers b;
  Tessellator t;
  t.build(m, b);
  ASSERT_EQ(b.positions.size(), 12u);
  const glm::vec3 up(0, 0, 1);
  size_t top_corners = 0;
  for (size_t i = 0; i < b.triangles.size(); i += 3) {
    const glm::vec3 a = b.positions[b.triangles[i]], c = b.positions[b.triangles[i + 1]], d = b.positions[b.triangles[i + 2]];
    if (glm::dot(glm::cross(c - a, d - a), up) < 0.5f) continue;  // not the top face
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(glm::length(b.normals[b.triangles[i + k]] - up), 0.0f, 1e-6f);
      ++top_corners;
    }
  }
  EXPECT_EQ(top_corners, 6u);
  // Vertex 4 = (0, 0, 1): the sides' sector averages faces x = 0 and y = 0.
  bool found = false;
  for (size_t k = 0; k < b.positions.size(); ++k)
    if (b.positions[k] == glm::vec3(0, 0, 1) && glm::length(b.normals[k] - up) > 0.5f) {
      EXPECT_NEAR(glm::length(b.normals[k] - glm::normalize(glm::vec3(-1, -1, 0))), 0.0f, 1e-4f);
      found = true;
    }
  EXPECT_TRUE(found);
  // Bottom vertices are not split: the diagonal normals of an unsplit cube corner.
  EXPECT_NEAR(glm::dot(b.normals[0], glm::normalize(glm::vec3(-1, -1, -1))), 1.0f, 1e-6f);
  // Positions move, copies follow, indices stay.
  qe::Mesh moved = m;
  for (auto& p : moved.position) p += glm::dvec3(0, 0, 3);
  const auto tris = b.triangles;
  ASSERT_TRUE(t.update_positions(moved, b));
  EXPECT_EQ(b.triangles, tris);
  for (size_t k = 8; k < 12; ++k) EXPECT_GE(b.positions[k].z, 4.0f - 1e-6f);  // copies of top vertices

  MeshBuffers dart;
  tessellate(unit_cube({{4, 5, 10.0f}}), dart);
  EXPECT_EQ(dart.positions.size(), 8u);
}

// Given normals stay where a vertex is not split; split vertices get sector normals.
TEST(Tessellate, GivenNormalsWithCreases) {
  qe::Mesh m = unit_cube({{4, 5, 10.0f}, {5, 7, 10.0f}, {7, 6, 10.0f}, {6, 4, 10.0f}});
  m.normal.assign(8, glm::dvec3(0, 1, 0));
  MeshBuffers b;
  tessellate(m, b);
  ASSERT_EQ(b.normals.size(), 12u);
  for (size_t v = 0; v < 4; ++v) EXPECT_EQ(b.normals[v], glm::vec3(0, 1, 0));
  size_t up = 0;
  for (size_t k = 4; k < 12; ++k) {  // the top vertices and their copies: sector normals
    EXPECT_NE(b.normals[k], glm::vec3(0, 1, 0)) << k;
    up += glm::length(b.normals[k] - glm::vec3(0, 0, 1)) < 1e-6f;
  }
  EXPECT_EQ(up, 4u);  // one top sector per split vertex
}

// The mesh's own sector normals (a subdivision result's one-sided limit normals) shade
// the sectors they name; a sector without one gets its facets' average.
TEST(Tessellate, GivenSectorNormals) {
  qe::Mesh m = unit_cube({{4, 5, 10.0f}, {5, 7, 10.0f}, {7, 6, 10.0f}, {6, 4, 10.0f}});
  m.normal.assign(8, glm::dvec3(0, 1, 0));
  // Every sharp quarter-edge out of a top vertex begins a sector: label each with a
  // normal of its own, except the side sector of vertex 4 (the one not holding the top face).
  std::vector<std::pair<qe::QEdge, glm::dvec3>> labels;
  for (qe::QEdge e = 0; e < 4 * m.edge_capacity(); e += 2) {
    if (!m.edge_alive(qe::edge_of(e)) || m.edge_sharpness[qe::edge_of(e)] <= 0.0f) continue;
    const glm::dvec3 p = m.position[m.org(e)], a = m.position[m.dest(e)] - p,
                     b = m.position[m.dest(m.onext(e))] - p;
    const bool top = glm::cross(a, b).z > 0.5;  // left(e), the sector's first facet, is the top face
    if (m.org(e) == 4 && !top) continue;
    labels.emplace_back(e, glm::normalize(glm::dvec3(0.1 * double(e % 7), top ? 0.2 : -0.3, 1.0)));
  }
  ASSERT_EQ(labels.size(), 7u);
  m.sector_normal = labels;
  EXPECT_TRUE(qe::check_mesh(m).empty());
  MeshBuffers b;
  tessellate(m, b);
  ASSERT_EQ(b.normals.size(), 12u);
  for (size_t v = 0; v < 4; ++v) EXPECT_EQ(b.normals[v], glm::vec3(0, 1, 0));  // not split
  // Each triangle corner at a top vertex carries the label of the sector it lies in:
  // the sector whose first facet has the triangle's facet normal.
  size_t checked = 0, averaged = 0;
  for (size_t i = 0; i < b.triangles.size(); i += 3) {
    const glm::vec3 a = b.positions[b.triangles[i]], c = b.positions[b.triangles[i + 1]], d = b.positions[b.triangles[i + 2]];
    const glm::vec3 fn = glm::normalize(glm::cross(c - a, d - a));
    for (int k = 0; k < 3; ++k) {
      const uint32_t o = b.triangles[i + k];
      if (b.positions[o].z < 0.5f) continue;
      const glm::vec3 got = b.normals[o];
      if (b.positions[o] == glm::vec3(0, 0, 1) && fn.z < 0.5f) {  // vertex 4's unlabelled side
        EXPECT_NEAR(glm::length(got - glm::normalize(glm::vec3(-1, -1, 0))), 0.0f, 1e-4f);
        ++averaged;
        continue;
      }
      // The label whose sector starts at this vertex on this triangle's side.
      bool ok = false;
      for (const auto& [e, n] : labels) {
        if (glm::vec3(m.position[m.org(e)]) != b.positions[o]) continue;
        const glm::dvec3 p = m.position[m.org(e)], x = m.position[m.dest(e)] - p, y = m.position[m.dest(m.onext(e))] - p;
        const bool top = glm::cross(x, y).z > 0.5;
        if (top == (fn.z > 0.5f)) ok = glm::length(got - glm::vec3(n)) < 1e-6f;
      }
      EXPECT_TRUE(ok) << "output vertex " << o;
      ++checked;
    }
  }
  EXPECT_GE(averaged, 2u);  // corners of the two side faces at vertex 4
  EXPECT_GE(checked, 12u);  // the top face's 6 and at least one per side face and top vertex
}

// Sharpness on boundary edges (or an open mesh's rim) does not split anything.
TEST(Tessellate, BoundarySharpnessDoesNotSplit) {
  qe::PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  s.add_facet({0, 1, 4, 3});
  s.add_facet({1, 2, 5, 4});
  s.edge_tags = {{0, 1, 10.0f}, {1, 2, 10.0f}, {2, 5, 10.0f}};
  qe::Mesh m;
  qe::build_mesh(s, m);
  MeshBuffers b;
  tessellate(m, b);
  EXPECT_EQ(b.positions.size(), 6u);
}

}  // namespace
}  // namespace slv::draw

namespace slv::draw {
namespace {

// Random creases on meshes with holes and high valences: the split stays consistent
// (every index in range, unit normals, every output vertex used or a mesh vertex, and
// each copy at its source's position), whatever sharp edges meet where.
TEST(Tessellate, RandomCreasesKeepTheBuffersConsistent) {
  uint32_t seed = 12345;
  auto rnd = [&] { seed = seed * 1664525u + 1013904223u; return seed >> 8; };
  size_t copies = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 3 + int(rnd() % 6);
    qe::PolygonSoup s;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) s.positions.push_back({double(i), double(j), 0.1 * double(rnd() % 7)});
    auto id = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        if (rnd() % 9 == 0) continue;  // a hole
        if (rnd() % 2) s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
        else {
          s.add_facet({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
          s.add_facet({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
      }
    for (int k = 0; k < 3 * n; ++k) {  // random tags on grid edges and diagonals
      const int i = int(rnd() % n), j = int(rnd() % n);
      const uint32_t a = id(i, j), b = rnd() % 3 == 0 ? id(i + 1, j + 1) : rnd() % 2 ? id(i + 1, j) : id(i, j + 1);
      s.edge_tags.push_back({a, b, rnd() % 2 ? 10.0f : 0.5f * float(rnd() % 5)});
    }
    qe::Mesh m;
    qe::build_mesh(s, m);
    if (trial % 3 == 0) m.normal.assign(m.vertex_count(), glm::dvec3(0, 0, 1));
    MeshBuffers b;
    Tessellator t;
    t.build(m, b);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_EQ(b.normals.size(), b.positions.size());
    ASSERT_GE(b.positions.size(), m.vertex_count());
    copies += b.positions.size() - m.vertex_count();
    std::vector<uint8_t> used(b.positions.size(), 0);
    for (uint32_t i : b.triangles) {
      ASSERT_LT(i, b.positions.size());
      used[i] = 1;
    }
    for (uint32_t i : b.edges) ASSERT_LT(i, m.vertex_count());
    for (size_t k = m.vertex_count(); k < b.positions.size(); ++k) EXPECT_TRUE(used[k]) << k;  // no idle copy
    for (const glm::vec3& nrm : b.normals) EXPECT_NEAR(glm::length(nrm), 1.0f, 1e-5f);
    for (auto& p : m.position) p.z += 1.0;
    ASSERT_TRUE(t.update_positions(m, b));
    for (uint32_t i : b.triangles) ASSERT_LT(i, b.positions.size());
  }
  EXPECT_GT(copies, 40u);  // the creases did meet at vertices
}

}  // namespace
}  // namespace slv::draw
