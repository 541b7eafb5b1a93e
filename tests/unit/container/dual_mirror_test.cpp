// dual_mesh and mirror_mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "io/mesh_io.h"
#include "algorithms/container/dual.h"
#include "algorithms/container/mirror.h"
#include "draw/tessellate.h"
#include "pieces.h"

namespace slv::algo {
namespace {

qe::Mesh merged_cube() {
  const qe::PolygonSoup sq = test::square();
  qe::Mesh m;
  merge_pieces(test::cube_pieces(sq), 0.0, m);
  return m;
}

void expect_vefg(const qe::Mesh& m, size_t v, size_t e, size_t f, long genus) {
  const auto errs = qe::check_mesh(m);
  ASSERT_TRUE(errs.empty()) << errs.front();
  const qe::Topology t = qe::topology(m);
  EXPECT_EQ(t.vertices - t.isolated_vertices, v);
  EXPECT_EQ(t.edges, e);
  EXPECT_EQ(t.facets, f);
  EXPECT_EQ(t.genus, genus);
  EXPECT_EQ(t.holes, 0u);
}

TEST(Dual, CubeToOctahedronAndBack) {
  const qe::Mesh cube = merged_cube();
  qe::Mesh octa, cube2;
  dual_mesh(cube, octa);
  expect_vefg(octa, 6, 12, 8, 0);
  for (qe::Index v = 0; v < 6; ++v) {
    EXPECT_EQ(qe::valence(octa, v), 4u);
    EXPECT_NEAR(glm::length(octa.position[v]), 0.5, 1e-12);  // the face centres
  }
  qe::for_each_facet(octa, [&](qe::Index f) { EXPECT_EQ(qe::face_degree(octa, f), 3u); });
  EXPECT_GT(test::signed_volume(octa), 0.0);  // still facing outward
  EXPECT_NEAR(test::signed_volume(octa), 4.0 / 3.0 * 0.125, 1e-12);  // octahedron of radius 1/2

  dual_mesh(octa, cube2);
  expect_vefg(cube2, 8, 12, 6, 0);
  for (qe::Index v = 0; v < 8; ++v)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::fabs(cube2.position[v][k]), 1.0 / 6.0, 1e-12);
  EXPECT_GT(test::signed_volume(cube2), 0.0);
  qe::for_each_facet(cube2, [&](qe::Index f) { EXPECT_EQ(qe::face_degree(cube2, f), 4u); });
}

TEST(Dual, EdgesKeepTheirRecordAndSharpness) {
  qe::Mesh cube = merged_cube();
  cube.edge_sharpness[5] = 3.0f;
  qe::Mesh octa;
  dual_mesh(cube, octa);
  EXPECT_EQ(octa.edge_sharpness[5], 3.0f);
  // Dual edge 5 joins the centres of the two faces primal edge 5 separates.
  const qe::QEdge e = qe::primal(5), d = qe::primal(5);
  const std::set<qe::Index> faces = {cube.left(e), cube.right(e)};
  EXPECT_EQ((std::set<qe::Index>{octa.org(d), octa.dest(d)}), faces);
}

TEST(Dual, MatchesTheSoupRuleOnClosedMeshes) {
  const qe::Mesh cube = merged_cube();
  qe::Mesh by_rot, by_soup;
  dual_mesh(cube, by_rot);
  qe::build_mesh(dual_soup(cube), by_soup);
  EXPECT_EQ(by_soup.edge_count(), by_rot.edge_count());
  EXPECT_EQ(by_soup.facet_count(), by_rot.facet_count());
  EXPECT_NEAR(test::signed_volume(by_soup), test::signed_volume(by_rot), 1e-12);
}

TEST(Dual, OpenMeshRuleInteriorVerticesOnly) {
  // 3 x 3 quad grid: 4 interior vertices -> a 2 x 2 grid of facet centres.
  qe::PolygonSoup g;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) g.positions.push_back({double(i), double(j), 0});
  for (uint32_t j = 0; j < 3; ++j)
    for (uint32_t i = 0; i < 3; ++i) g.add_facet({j * 4 + i, j * 4 + i + 1, j * 4 + i + 5, j * 4 + i + 4});
  qe::Mesh grid, d;
  qe::build_mesh(g, grid);
  dual_mesh(grid, d);
  ASSERT_TRUE(qe::check_mesh(d).empty());
  const qe::Topology t = qe::topology(d);
  EXPECT_EQ(t.vertices - t.isolated_vertices, 9u);
  EXPECT_EQ(t.edges, 12u);
  EXPECT_EQ(t.facets, 4u);
  EXPECT_EQ(t.holes, 1u);
  // Same orientation as the grid (counterclockwise seen from +z).
  qe::for_each_facet(d, [&](qe::Index f) {
    const qe::QEdge e = d.face_edge(f);
    const glm::dvec3 a = d.position[d.org(e)], b = d.position[d.dest(e)], c = d.position[d.dest(d.lnext(e))];
    EXPECT_GT(glm::cross(b - a, c - b).z, 0.0);
  });
  // A single quad has no interior vertex: the dual is empty of facets.
  qe::PolygonSoup q;
  q.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  q.add_facet({0, 1, 2, 3});
  qe::build_mesh(q, grid);
  dual_mesh(grid, d);
  EXPECT_EQ(d.facet_count(), 0u);
  EXPECT_EQ(d.edge_count(), 0u);
}

// Facet loops as exported (OBJ), one vector per facet.
std::vector<std::vector<uint32_t>> exported_facets(const qe::Mesh& m) {
  qe::PolygonSoup s;
  std::string err;
  EXPECT_TRUE(io::read_obj(io::write_obj(qe::mesh_to_soup(m)), s, &err)) << err;
  std::vector<std::vector<uint32_t>> out;
  for (size_t f = 0; f < s.facet_count(); ++f)
    out.emplace_back(s.facet_vertices.begin() + s.facet_start[f], s.facet_vertices.begin() + s.facet_start[f + 1]);
  return out;
}

TEST(Mirror, ReversesEveryFacetKeepsVerticesAndSharpness) {
  qe::Mesh cube = merged_cube();
  cube.edge_sharpness[3] = 2.0f;
  cube.normal.assign(cube.vertex_count(), glm::dvec3(0, 0, 1));
  qe::Mesh mir;
  mirror_mesh(cube, mir);
  expect_vefg(mir, 8, 12, 6, 0);
  EXPECT_NEAR(test::signed_volume(mir), -1.0, 1e-12);
  EXPECT_EQ(mir.position, cube.position);
  EXPECT_EQ(mir.edge_sharpness[3], 2.0f);
  EXPECT_EQ(mir.normal[0], glm::dvec3(0, 0, -1));
  const auto a = exported_facets(cube), b = exported_facets(mir);
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(std::set<uint32_t>(a[f].begin(), a[f].end()), std::set<uint32_t>(b[f].begin(), b[f].end()));
    // b[f] is a[f] reversed, up to where the loop starts.
    std::vector<uint32_t> r(a[f].rbegin(), a[f].rend());
    auto it = std::find(r.begin(), r.end(), b[f][0]);
    ASSERT_NE(it, r.end());
    std::rotate(r.begin(), it, r.end());
    EXPECT_EQ(r, b[f]) << "facet " << f;
  }
  qe::Mesh back;
  mirror_mesh(mir, back);
  EXPECT_NEAR(test::signed_volume(back), 1.0, 1e-12);
  EXPECT_TRUE(qe::check_mesh(back).empty());
}

// Sector normals (qe::Mesh::sector_normal) follow the reversal: the renderer shades
// the same sectors with the negated normals, and mirroring twice restores them.
TEST(Mirror, SectorNormalsFollowTheReversedRings) {
  qe::PolygonSoup s;
  s.edge_tags = {{4, 5, 10.0f}, {5, 7, 10.0f}, {7, 6, 10.0f}, {6, 4, 10.0f}};  // a crease loop
  for (int i = 0; i < 8; ++i) s.positions.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  for (auto f : {std::initializer_list<uint32_t>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2},
                 {1, 3, 7, 5}})
    s.add_facet(f);
  qe::Mesh m;
  qe::build_mesh(s, m);
  m.normal.assign(8, glm::dvec3(0, 1, 0));
  for (qe::QEdge e = 0; e < 4 * m.edge_capacity(); e += 2)
    if (m.edge_alive(qe::edge_of(e)) && m.edge_sharpness[qe::edge_of(e)] > 0.0f)
      m.sector_normal.emplace_back(e, glm::normalize(glm::dvec3(double(e % 5), 1.0, double(e % 3))));
  ASSERT_EQ(m.sector_normal.size(), 8u);
  qe::Mesh mir, back;
  mirror_mesh(m, mir);
  ASSERT_TRUE(qe::check_mesh(mir).empty()) << qe::check_mesh(mir).front();
  mirror_mesh(mir, back);
  ASSERT_EQ(back.sector_normal.size(), m.sector_normal.size());
  for (size_t i = 0; i < m.sector_normal.size(); ++i) {
    EXPECT_EQ(back.sector_normal[i].first, m.sector_normal[i].first);
    EXPECT_EQ(back.sector_normal[i].second, m.sector_normal[i].second);
  }
  // Tessellated, every triangle corner of the mirror has the negated normal of the
  // original's corner at the same place on the same facet.
  draw::MeshBuffers a, b;
  draw::tessellate(m, a);
  draw::tessellate(mir, b);
  auto corners = [](const draw::MeshBuffers& t, float sign) {
    std::vector<std::array<float, 9>> out;  // facet normal (sign-corrected), position, shading normal
    for (size_t i = 0; i < t.triangles.size(); i += 3) {
      const glm::vec3 p0 = t.positions[t.triangles[i]], p1 = t.positions[t.triangles[i + 1]], p2 = t.positions[t.triangles[i + 2]];
      const glm::vec3 fn = sign * glm::normalize(glm::cross(p1 - p0, p2 - p0));
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 p = t.positions[t.triangles[i + k]], n = sign * t.normals[t.triangles[i + k]];
        out.push_back({std::round(fn.x), std::round(fn.y), std::round(fn.z), p.x, p.y, p.z, std::round(n.x * 1e4f),
                       std::round(n.y * 1e4f), std::round(n.z * 1e4f)});
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  };
  EXPECT_EQ(corners(a, 1.0f), corners(b, -1.0f));
}

TEST(Mirror, OpenMeshKeepsItsHole) {
  const qe::PolygonSoup sq = test::square();
  qe::Mesh open, mir;
  merge_pieces(test::cube_pieces(sq, 0), 0.0, open);
  mirror_mesh(open, mir);
  ASSERT_TRUE(qe::check_mesh(mir).empty()) << qe::check_mesh(mir).front();
  EXPECT_EQ(qe::topology(mir).boundary_edges, 4u);
  EXPECT_EQ(qe::topology(mir).holes, 1u);
  EXPECT_EQ(qe::boundary_loops(mir).at(0).size(), 4u);
}

// Surfaces (dual.h): a dual facet stands for a primal vertex and takes the surface of
// the lowest-numbered facet around it. The surfaces are a permutation of the facet
// numbers so that the lowest-numbered facet and the lowest surface id differ.
std::vector<int32_t> lowest_facet_surface_per_vertex(const qe::Mesh& m) {
  std::vector<int32_t> out(m.vertex_count(), -1);
  std::vector<qe::Index> lowest(m.vertex_count(), qe::kNone);
  qe::for_each_facet(m, [&](qe::Index f) {
    for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(f))) lowest[m.org(e)] = std::min(lowest[m.org(e)], f);
  });
  for (qe::Index v = 0; v < m.vertex_count(); ++v)
    if (lowest[v] != qe::kNone) out[v] = m.face_surface[lowest[v]];
  return out;
}

TEST(Dual, FacetsTakeTheLowestNumberedSurfaceAroundTheirVertex) {
  qe::Mesh cube = merged_cube();
  const int32_t surfaces[6] = {13, 11, 15, 10, 14, 12};
  qe::for_each_facet(cube, [&](qe::Index f) { cube.face_surface[f] = surfaces[f]; });
  const std::vector<int32_t> expected = lowest_facet_surface_per_vertex(cube);
  qe::Mesh octa;
  dual_mesh(cube, octa);
  size_t facets = 0;
  qe::for_each_facet(octa, [&](qe::Index f) {
    ASSERT_LT(f, expected.size());  // dual facet f is primal vertex f
    EXPECT_EQ(octa.face_surface[f], expected[f]) << "dual facet " << f;
    EXPECT_NE(octa.face_surface[f], -1);
    ++facets;
  });
  EXPECT_EQ(facets, 8u);
  // Without surfaces, every dual facet inherits.
  qe::Mesh plain;
  dual_mesh(merged_cube(), plain);
  qe::for_each_facet(plain, [&](qe::Index f) { EXPECT_EQ(plain.face_surface[f], -1); });
}

TEST(Dual, OpenMeshFacetsTakeTheLowestNumberedSurfaceAroundTheirVertex) {
  qe::PolygonSoup g;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) g.positions.push_back({double(i), double(j), 0});
  for (uint32_t j = 0; j < 3; ++j)
    for (uint32_t i = 0; i < 3; ++i) {
      g.add_facet({j * 4 + i, j * 4 + i + 1, j * 4 + i + 5, j * 4 + i + 4});
      g.facet_surface.push_back(int32_t(40 - 3 * j - i));  // decreasing: lowest facet != lowest id
    }
  qe::Mesh grid, d;
  qe::build_mesh(g, grid);
  dual_mesh(grid, d);
  // Each dual facet is a quad around interior vertex (i, j), i, j in 1..2, whose
  // lowest-numbered facet is the one at (i - 1, j - 1).
  std::multiset<int32_t> got, want;
  qe::for_each_facet(d, [&](qe::Index f) { got.insert(d.face_surface[f]); });
  for (int j = 1; j <= 2; ++j)
    for (int i = 1; i <= 2; ++i) want.insert(40 - 3 * (j - 1) - (i - 1));
  EXPECT_EQ(got, want);
}

// Mirror reverses every facet in place: facet f keeps its surface.
TEST(Mirror, FacetsKeepTheirSurfaces) {
  qe::Mesh cube = merged_cube();
  qe::for_each_facet(cube, [&](qe::Index f) { cube.face_surface[f] = int32_t(50 + f); });
  qe::Mesh mir;
  mirror_mesh(cube, mir);
  EXPECT_EQ(mir.face_surface, cube.face_surface);
}

}  // namespace
}  // namespace slv::algo
