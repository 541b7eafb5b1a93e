// Limit normals of Catmull-Clark and Loop against OpenSubdiv's Limit() tangents on the
// feature shapes: every vertex where the limit normal is one direction (interior
// smooth and dart vertices, boundary creases and corners) within 1e-6 of the oracle;
// interior creases and corners (two normals in the limit) get the averaged normal, and
// interior creases also each side's one-sided normal (against the cage cut open along
// the crease).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>
#include <tuple>

#include <glm/glm.hpp>

#include "algorithms/subdivision/limit_normals.h"
#include "algorithms/subdivision/subdivision.h"
#include "quadedge/checks.h"
#include "osd_oracle.h"
#include "shapes.h"
#include "util/parallel.h"

namespace slv {
namespace {

using algo::BoundaryInterpolation;
using algo::Scheme;
using algo::Subdivider;
using Osd = test::OsdLimitNormals;

struct Tally {
  size_t compared = 0, two_sided = 0;
};

void expect_normals_match(const test::Shape& shape, Scheme scheme, test::OsdScheme osd, int level, Tally& tally,
                          BoundaryInterpolation bi = BoundaryInterpolation::EdgeOnly) {
  SCOPED_TRACE(shape.name + " level " + std::to_string(level));
  Subdivider s;
  s.rebuild(test::to_mesh(shape.soup), {scheme, level, bi});
  const qe::Mesh& r = s.result();
  ASSERT_EQ(r.normal.size(), r.vertex_count());
  EXPECT_EQ(s.stats().limit_normals + s.stats().averaged_normals, r.vertex_count());
  const Osd o = test::osd_limit_normals(shape.soup, osd,
                                        level, bi == BoundaryInterpolation::EdgeAndCorner ? test::OsdBoundary::EdgeAndCorner
                                                                                           : test::OsdBoundary::EdgeOnly);
  const double diag = test::bbox_diagonal(o.position);
  std::vector<uint32_t> match;
  std::string why;
  ASSERT_GE(test::max_matched_distance(r.position, o.position, 1e-3 * diag, &why, &match), 0.0) << why;
  size_t averaged_expected = 0;
  for (size_t i = 0; i < r.vertex_count(); ++i) {
    const uint32_t j = match[i];
    const glm::dvec3 n = r.normal[i];
    ASSERT_NEAR(glm::length(n), 1.0, 1e-12) << "vertex " << i;
    const bool one_sided = o.boundary[j] || o.rule[j] == Osd::Smooth || o.rule[j] == Osd::Dart;
    if (one_sided) {
      ASSERT_GT(glm::length(o.normal[j]), 0.5) << "oracle normal of vertex " << j;
      EXPECT_LE(glm::length(n - o.normal[j]), 1e-6)
          << "vertex " << i << " rule " << int(o.rule[j]) << " boundary " << int(o.boundary[j]) << ": ours (" << n.x
          << ", " << n.y << ", " << n.z << ") oracle (" << o.normal[j].x << ", " << o.normal[j].y << ", "
          << o.normal[j].z << ")";
      ++tally.compared;
    } else {
      // OpenSubdiv returns one side of the crease; the average lies between the sides.
      EXPECT_GT(glm::dot(n, o.normal[j]), 0.0) << "vertex " << i;
      ++tally.two_sided;
      ++averaged_expected;
    }
  }
  EXPECT_EQ(s.stats().averaged_normals, averaged_expected);
}

TEST(SubdivisionLimitNormals, CatmullClarkMatchesOpenSubdiv) {
  Tally t;
  for (const auto& shape : test::catmark_shapes())
    for (int level = 1; level <= 3; ++level) expect_normals_match(shape, Scheme::CatmullClark, test::OsdScheme::Catmark, level, t);
  EXPECT_GT(t.compared, 10000u);
  EXPECT_GT(t.two_sided, 100u);  // the creased cubes and corners reach that branch
}

TEST(SubdivisionLimitNormals, LoopMatchesOpenSubdiv) {
  Tally t;
  for (const auto& shape : test::loop_shapes())
    for (int level = 1; level <= 3; ++level) expect_normals_match(shape, Scheme::Loop, test::OsdScheme::Loop, level, t);
  EXPECT_GT(t.compared, 10000u);
  EXPECT_GT(t.two_sided, 50u);
}

TEST(SubdivisionLimitNormals, EdgeAndCornerBoundaryCorners) {
  Tally t;
  const test::Shape grid{"open_grid", test::open_grid(3)};
  const test::Shape tri{"open_tri_grid", test::triangulated(test::open_grid(3))};
  for (int level = 1; level <= 3; ++level) {
    expect_normals_match(grid, Scheme::CatmullClark, test::OsdScheme::Catmark, level, t, BoundaryInterpolation::EdgeAndCorner);
    expect_normals_match(tri, Scheme::Loop, test::OsdScheme::Loop, level, t, BoundaryInterpolation::EdgeAndCorner);
  }
  EXPECT_GT(t.compared, 500u);
}

// Independent of the oracle: a planar grid's normals are exactly +z (the orientation
// of the ccw facets), a closed convex cage's point outwards.
TEST(SubdivisionLimitNormals, OrientationFollowsTheFacets) {
  for (Scheme sc : {Scheme::CatmullClark, Scheme::Loop}) {
    auto soup = sc == Scheme::Loop ? test::triangulated(test::open_grid(4)) : test::open_grid(4);
    for (auto& p : soup.positions) p.z = 0.0;  // (the test grid has bumps)
    Subdivider s;
    s.rebuild(test::to_mesh(soup), {sc, 2, BoundaryInterpolation::EdgeOnly});
    for (const auto& n : s.result().normal) EXPECT_NEAR(glm::length(n - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
    const auto cube = sc == Scheme::Loop ? test::triangulated(test::cube()) : test::cube();
    Subdivider c;
    c.rebuild(test::to_mesh(cube), {sc, 3, BoundaryInterpolation::EdgeOnly});
    glm::dvec3 centre(0.0);
    for (const auto& p : c.result().position) centre += p;
    centre /= double(c.result().vertex_count());
    for (size_t v = 0; v < c.result().vertex_count(); ++v)
      EXPECT_GT(glm::dot(c.result().normal[v], c.result().position[v] - centre), 0.0) << v;
  }
}

// A position update recomputes the normals (and the sides of interior creases): equal
// to a fresh rebuild at the moved cage.
void expect_normals_follow(qe::Mesh control, int level, double min_move) {
  Subdivider s;
  s.rebuild(control, {Scheme::CatmullClark, level, BoundaryInterpolation::EdgeOnly});
  const auto before = s.result().normal;
  const auto sides_before = s.result().sector_normal;
  for (auto& p : control.position) p.z += 0.3 * p.x * p.x + 0.2 * p.x * p.y;
  s.update_positions(control.position);
  Subdivider fresh;
  fresh.rebuild(control, {Scheme::CatmullClark, level, BoundaryInterpolation::EdgeOnly});
  const qe::Mesh &a = s.result(), &b = fresh.result();
  ASSERT_EQ(a.normal.size(), b.normal.size());
  ASSERT_EQ(a.sector_normal.size(), b.sector_normal.size());
  double moved = 0.0;
  for (size_t v = 0; v < before.size(); ++v) {
    EXPECT_LE(glm::length(a.normal[v] - b.normal[v]), 1e-12);
    moved = std::max(moved, glm::length(a.normal[v] - before[v]));
  }
  for (size_t i = 0; i < a.sector_normal.size(); ++i) {
    EXPECT_EQ(a.sector_normal[i].first, b.sector_normal[i].first);
    EXPECT_LE(glm::length(a.sector_normal[i].second - b.sector_normal[i].second), 1e-12);
    moved = std::max(moved, glm::length(a.sector_normal[i].second - sides_before[i].second));
  }
  EXPECT_GT(moved, min_move);
  EXPECT_EQ(s.stats().topology_builds, 1u);
}

TEST(SubdivisionLimitNormals, FollowPositionUpdates) { expect_normals_follow(test::to_mesh(test::torus(8, 6)), 3, 0.1); }

// Only Catmull-Clark and Loop at levels >= 1 have limit normals, and only when asked.
TEST(SubdivisionLimitNormals, OnlyWhereDefined) {
  const qe::Mesh tri = test::to_mesh(test::octahedron());
  for (Scheme sc : {Scheme::Triangle, Scheme::Butterfly, Scheme::Zorin, Scheme::DooSabin, Scheme::Sqrt3}) {
    Subdivider s;
    s.rebuild(tri, {sc, 2, BoundaryInterpolation::EdgeOnly});
    EXPECT_TRUE(s.result().normal.empty()) << algo::scheme_name(sc);
  }
  Subdivider off;
  algo::SubdivisionOptions o{Scheme::Loop, 2, BoundaryInterpolation::EdgeOnly};
  o.limit_normals = false;
  off.rebuild(tri, o);
  EXPECT_TRUE(off.result().normal.empty());
  Subdivider on;
  on.rebuild(tri, {Scheme::Loop, 2, BoundaryInterpolation::EdgeOnly});
  EXPECT_EQ(on.result().normal.size(), on.result().vertex_count());
  on.rebuild(tri, {Scheme::Loop, 0, BoundaryInterpolation::EdgeOnly});  // the control mesh itself
  EXPECT_TRUE(on.result().normal.empty());
}

// Beyond kLimitNormalMaxVertices the rebuild leaves the normals to the renderer.
TEST(SubdivisionLimitNormals, LargeMeshesLeaveNormalsToTheRenderer) {
  const qe::Mesh cage = test::to_mesh(test::torus(40, 40));  // 1600 quads
  Subdivider s;
  s.rebuild(cage, {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});  // 102400 vertices
  ASSERT_LE(s.result().vertex_count(), algo::kLimitNormalMaxVertices);
  EXPECT_EQ(s.result().normal.size(), s.result().vertex_count());
  s.rebuild(cage, {Scheme::CatmullClark, 4, BoundaryInterpolation::EdgeOnly});  // 409600
  ASSERT_GT(s.result().vertex_count(), algo::kLimitNormalMaxVertices);
  EXPECT_TRUE(s.result().normal.empty());
  EXPECT_EQ(s.stats().limit_normals, 0u);
}

// Interior crease vertices: both sides' one-sided limit normals (sector_normal). On
// either side of an infinitely sharp crease the surface refines as if cut open along
// it (the crease rules are the boundary rules), so OpenSubdiv's boundary normals on the
// cut-open cage are the oracle for both sides; its Limit() on the uncut cage gives one
// of the two.
const test::Shape& shape_named(const std::vector<test::Shape>& shapes, const std::string& name) {
  for (const auto& s : shapes)
    if (s.name == name) return s;
  throw std::runtime_error("no shape " + name);
}

// The cage cut open into pieces along its sharp edges: facet f goes to piece
// piece(f), every piece gets its own copies of its vertices, and the copies of the
// vertices that are Corners in the cage (three or more sharp edges) are corners (the
// cut is a boundary, and the corner rule must stay a corner rule there).
qe::PolygonSoup cut_open(const qe::PolygonSoup& tagged, const std::function<uint32_t(size_t)>& piece,
                         const std::vector<uint32_t>& corners) {
  qe::PolygonSoup out;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> copy;  // (piece, vertex) -> copy
  for (size_t f = 0; f + 1 < tagged.facet_start.size(); ++f) {
    std::vector<uint32_t> vs(tagged.facet_vertices.begin() + tagged.facet_start[f],
                             tagged.facet_vertices.begin() + tagged.facet_start[f + 1]);
    for (uint32_t& v : vs) {
      const auto [it, fresh] = copy.try_emplace({piece(f), v}, uint32_t(out.positions.size()));
      if (fresh) {
        out.positions.push_back(tagged.positions[v]);
        out.vertex_corner.push_back(std::find(corners.begin(), corners.end(), v) != corners.end());
      }
      v = it->second;
    }
    out.add_facet(vs.data(), vs.size());
  }
  return out;
}

// Every interior crease or corner vertex has one normal per sector, each equal to
// OpenSubdiv's boundary normal at one of the vertex's copies on the cut-open cage and
// belonging to its own sector; OpenSubdiv's own one-sided normal on the uncut cage is
// one of them.
void expect_sides_match(const std::string& name, const qe::PolygonSoup& cage, const qe::PolygonSoup& cut,
                        Scheme scheme, test::OsdScheme osd, size_t min_split) {
  for (int level = 1; level <= 3; ++level) {
    SCOPED_TRACE(name + " level " + std::to_string(level));
    Subdivider s;
    s.rebuild(test::to_mesh(cage), {scheme, level, BoundaryInterpolation::EdgeOnly});
    const qe::Mesh& r = s.result();
    const Osd whole = test::osd_limit_normals(cage, osd, level);
    const Osd open = test::osd_limit_normals(cut, osd, level);
    const double diag = test::bbox_diagonal(whole.position);
    std::vector<uint32_t> match;
    ASSERT_GE(test::max_matched_distance(r.position, whole.position, 1e-3 * diag, nullptr, &match), 0.0);
    // The interior Crease and Corner vertices by OpenSubdiv's rules, and nothing else.
    size_t split = 0;
    for (size_t j = 0; j < whole.rule.size(); ++j)
      split += !whole.boundary[j] && (whole.rule[j] == Osd::Crease || whole.rule[j] == Osd::Corner);
    EXPECT_GE(split, min_split);
    EXPECT_EQ(s.stats().sector_normal_vertices, split);
    EXPECT_TRUE(std::is_sorted(r.sector_normal.begin(), r.sector_normal.end(),
                               [](const auto& a, const auto& b) { return a.first < b.first; }));
    EXPECT_TRUE(qe::check_mesh(r).empty());
    std::map<qe::Index, size_t> sectors_at;
    for (const auto& [e, n] : r.sector_normal) ++sectors_at[r.org(e)];
    EXPECT_EQ(sectors_at.size(), split);
    for (size_t i = 0; i < r.sector_normal.size(); ++i) {
      const auto [e, n] = r.sector_normal[i];
      const qe::Index v = r.org(e);
      ASSERT_NEAR(glm::length(n), 1.0, 1e-12);
      // The cut cage's copies of this vertex, one per sector.
      std::vector<glm::dvec3> sides;
      for (size_t j = 0; j < open.position.size(); ++j)
        if (glm::length(open.position[j] - r.position[v]) <= 1e-9 * diag) {
          EXPECT_TRUE(open.boundary[j]);
          sides.push_back(open.normal[j]);
        }
      ASSERT_EQ(sides.size(), sectors_at[v]) << "vertex " << v;
      double best = 1e300;
      for (const auto& side : sides) best = std::min(best, glm::length(n - side));
      EXPECT_LE(best, 1e-6) << "vertex " << v << " sector of quarter-edge " << e;
      // Each normal belongs to its own sector: closer to that sector's facets (walked
      // from e to the next sharp edge) than any other sector's normal is.
      glm::dvec3 facets(0.0);
      for (qe::QEdge a = e;;) {
        const qe::QEdge b = r.onext(a);
        facets += glm::cross(r.position[r.dest(a)] - r.position[v], r.position[r.dest(b)] - r.position[v]);
        if (r.edge_sharpness[qe::edge_of(b)] > 0.0f) break;
        a = b;
      }
      for (size_t k = 0; k < r.sector_normal.size(); ++k) {
        if (k == i || r.org(r.sector_normal[k].first) != v) continue;
        EXPECT_GT(glm::length(r.sector_normal[k].second - n), 1e-3);  // really different sides
        EXPECT_GT(glm::dot(n, facets), glm::dot(r.sector_normal[k].second, facets)) << "vertex " << v;
      }
      bool osd_is_one = false;
      for (const auto& side : sides) osd_is_one |= glm::length(whole.normal[match[v]] - side) <= 1e-6;
      EXPECT_TRUE(osd_is_one) << "vertex " << v;
    }
  }
}

// The cube with its top face ringed by an infinite crease (crease vertices only), and
// the cube with all 12 edges infinitely sharp (crease vertices and 3-sector corners).
TEST(SubdivisionLimitNormals, CreaseSidesMatchTheCutOpenSurface) {
  const std::vector<uint32_t> loop = {0, 1, 2, 3};  // the tagged cubes' infinite crease (shapes.cpp)
  for (const auto& [shape, scheme, osd, group] :
       {std::tuple{shape_named(test::catmark_shapes(), "cube_crease_inf"), Scheme::CatmullClark,
                   test::OsdScheme::Catmark, 1},
        std::tuple{shape_named(test::loop_shapes(), "tri_cube_crease_inf"), Scheme::Loop, test::OsdScheme::Loop, 2}}) {
    const qe::PolygonSoup& cage = shape.soup;
    const uint32_t per_face = uint32_t(group);  // facets per cube face (triangulated: 2)
    auto on_loop = [&](size_t f) {
      for (uint32_t k = cage.facet_start[f]; k < cage.facet_start[f + 1]; ++k)
        if (std::find(loop.begin(), loop.end(), cage.facet_vertices[k]) == loop.end()) return 0u;
      return 1u;
    };
    expect_sides_match(shape.name, cage, cut_open(cage, on_loop, {}), scheme, osd, 4);
    // All twelve cube edges sharp (a triangulated cube's diagonals stay smooth): every
    // cube face is a piece of its own, every cube vertex a corner.
    qe::PolygonSoup sharp = test::cube();
    if (scheme == Scheme::Loop) sharp = test::triangulated(sharp);
    for (size_t f = 0; f + 1 < test::cube().facet_start.size(); ++f) {
      const qe::PolygonSoup q = test::cube();
      for (uint32_t k = q.facet_start[f]; k < q.facet_start[f + 1]; ++k) {
        const uint32_t a = q.facet_vertices[k], b = q.facet_vertices[k + 1 == q.facet_start[f + 1] ? q.facet_start[f] : k + 1];
        if (a < b) sharp.edge_tags.push_back({a, b, 10.0f});
      }
    }
    ASSERT_EQ(sharp.edge_tags.size(), 12u);
    expect_sides_match(shape.name + " all edges sharp", sharp,
                       cut_open(sharp, [&](size_t f) { return uint32_t(f / per_face); }, {0, 1, 2, 3, 4, 5, 6, 7}),
                       scheme, osd, 8);
  }
}

// Sector normals follow position updates and are off where limit normals are.
TEST(SubdivisionLimitNormals, CreaseSidesFollowUpdates) {
  const qe::Mesh control = test::to_mesh(shape_named(test::catmark_shapes(), "cube_crease_inf").soup);
  expect_normals_follow(control, 2, 1e-3);
  Subdivider s;
  s.rebuild(control, {Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly});
  EXPECT_FALSE(s.result().sector_normal.empty());
  algo::SubdivisionOptions off{Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly};
  off.limit_normals = false;
  s.rebuild(control, off);
  EXPECT_TRUE(s.result().sector_normal.empty());
  EXPECT_EQ(s.stats().sector_normal_vertices, 0u);
}

// The two-thread split (above 50k vertices) gives the one-thread result.
TEST(SubdivisionLimitNormals, TwoThreadsSameNormals) {
  Subdivider s;
  s.rebuild(test::to_mesh(test::torus(64, 64)), {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});
  ASSERT_GT(s.result().vertex_count(), 100'000u);
  const bool saved = util::second_thread_allowed();
  std::vector<glm::dvec3> one, two;
  util::second_thread_allowed() = false;
  const auto c1 = algo::subdiv::limit_normals(s.result(), true, one);
  util::second_thread_allowed() = true;
  const auto c2 = algo::subdiv::limit_normals(s.result(), true, two);
  util::second_thread_allowed() = saved;
  EXPECT_EQ(one, two);
  EXPECT_EQ(c1.limit, c2.limit);
  EXPECT_EQ(c1.limit, s.result().vertex_count());  // a smooth closed torus: all limit normals
}

}  // namespace
}  // namespace slv
