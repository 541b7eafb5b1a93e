// Texture coordinates from the soup to the screen: per-vertex values and seam corners
// (qe::PolygonSoup::corner_texcoords -> qe::Mesh::corner_texcoord) through the
// builder, mesh_to_soup, mirror and merge; the tessellator's seam copies; and the
// (u, v) domains of a primitive and of a sweep, checked against their positions.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

#include "algorithms/container/merge.h"
#include "algorithms/container/mirror.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sweep/sweep.h"
#include "draw/tessellate.h"
#include "quadedge/builder.h"
#include "quadedge/checks.h"
#include "quadedge/traverse.h"

using namespace slv;

namespace {

constexpr double kPi = std::numbers::pi;

// The value each (vertex, facet) corner of a mesh reads.
std::map<std::pair<qe::Index, qe::Index>, glm::dvec3> corner_values(const qe::Mesh& m) {
  std::map<std::pair<qe::Index, qe::Index>, glm::dvec3> out;
  qe::for_each_facet(m, [&](qe::Index f) {
    for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(f))) out[{m.org(e), f}] = m.texcoord_at(e);
  });
  return out;
}

// A square of two triangles, (0,0) (1,0) (1,1) (0,1), uv = xy, and the second triangle's
// corner at vertex 0 given (5, 5) instead.
qe::PolygonSoup square_with_seam(bool flip_second) {
  qe::PolygonSoup s;
  for (glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)}) {
    s.positions.push_back(p);
    s.texcoords.push_back(p);
  }
  s.add_facet({0, 1, 2});
  if (flip_second) s.add_facet({0, 3, 2});  // wound against its neighbour: the builder flips it
  else s.add_facet({0, 2, 3});
  s.corner_texcoords.push_back({3, glm::dvec3(5, 5, 0)});  // facet 1's first corner: vertex 0
  return s;
}

void expect_square_seam(const qe::Mesh& m) {
  EXPECT_TRUE(qe::check_mesh(m).empty());
  ASSERT_EQ(m.corner_texcoord.size(), 1u);
  EXPECT_EQ(m.org(m.corner_texcoord[0].first), 0u);
  const auto values = corner_values(m);
  int seen = 0;
  for (const auto& [key, uv] : values) {
    const auto [v, f] = key;
    const bool second = values.count({3, f}) > 0;  // the facet with vertex 3
    const glm::dvec3 want = (v == 0 && second) ? glm::dvec3(5, 5, 0) : m.position[v];
    EXPECT_EQ(uv, want) << "vertex " << v << " facet " << f;
    ++seen;
  }
  EXPECT_EQ(seen, 6);
}

}  // namespace

TEST(Texcoords, SeamCornerReachesItsQuarterEdge) {
  qe::Mesh m;
  const qe::BuildReport r = qe::build_mesh(square_with_seam(false), m);
  EXPECT_TRUE(r.ok()) << r.summary();
  expect_square_seam(m);
}

TEST(Texcoords, SeamCornerFollowsAFlippedFacet) {
  qe::Mesh m;
  const qe::BuildReport r = qe::build_mesh(square_with_seam(true), m);
  ASSERT_EQ(r.flipped_facets.size(), 1u);
  expect_square_seam(m);
}

TEST(Texcoords, CornerEqualToItsVertexIsNotKept) {
  qe::PolygonSoup s = square_with_seam(false);
  s.corner_texcoords[0].second = glm::dvec3(0, 0, 0);  // vertex 0's own value
  qe::Mesh m;
  qe::build_mesh(s, m);
  EXPECT_TRUE(m.corner_texcoord.empty());
}

TEST(Texcoords, SoupRoundTripKeepsEveryCorner) {
  qe::Mesh a, b;
  qe::build_mesh(square_with_seam(false), a);
  qe::build_mesh(qe::mesh_to_soup(a), b);
  EXPECT_EQ(corner_values(a), corner_values(b));
  EXPECT_EQ(b.corner_texcoord.size(), 1u);
}

TEST(Texcoords, MirrorKeepsEachCornersValue) {
  qe::Mesh a, b;
  qe::build_mesh(square_with_seam(false), a);
  algo::mirror_mesh(a, b);
  EXPECT_TRUE(qe::check_mesh(b).empty());
  EXPECT_EQ(corner_values(a), corner_values(b));  // same vertices, same faces, reversed rings
}

TEST(Texcoords, MergeKeepsBothPiecesValuesWhereTheyWeld) {
  // Two unit squares sharing the edge x = 1; the right one's uv is offset by 5.
  qe::PolygonSoup left, right;
  for (glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)}) {
    left.positions.push_back(p);
    left.texcoords.push_back(p);
    right.positions.push_back(p + glm::dvec3(1, 0, 0));
    right.texcoords.push_back(p + glm::dvec3(5, 0, 0));
  }
  left.add_facet({0, 1, 2, 3});
  right.add_facet({0, 1, 2, 3});
  qe::Mesh m;
  const algo::MergeResult r = algo::merge_pieces({{&left, glm::dmat4(1.0), "l"}, {&right, glm::dmat4(1.0), "r"}}, 0, m);
  EXPECT_EQ(r.welded_vertices, 6u);
  EXPECT_TRUE(qe::check_mesh(m).empty());
  EXPECT_EQ(m.corner_texcoord.size(), 2u);  // the right square's corners on the shared edge
  qe::for_each_facet(m, [&](qe::Index f) {
    // Which piece the facet came from, by where it is (its centroid's x), not by the
    // coordinates under test: the right square is x in [1, 2].
    glm::dvec3 centroid(0.0);
    int corners = 0;
    for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(f))) {
      centroid += m.position[m.org(e)];
      ++corners;
    }
    const bool right_facet = centroid.x / corners > 1.0;
    // Each corner's uv is its own piece's: the right piece's is its position plus (4 0 0),
    // also at the two vertices it shares with the left one (whose value they hold).
    for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(f))) {
      const glm::dvec3 p = m.position[m.org(e)];
      EXPECT_EQ(m.texcoord_at(e), right_facet ? p + glm::dvec3(4, 0, 0) : p);
    }
  });
}

TEST(Texcoords, SphereDomainMatchesItsPositionsWithoutASeamTriangle) {
  algo::SphereSpec spec;
  spec.thetaslices = 12;
  spec.phislices = 6;
  spec.radius = 2.0;
  qe::Mesh m;
  const algo::PrimitiveResult r = algo::sphere(spec, m);
  ASSERT_TRUE(r.report.ok());
  ASSERT_TRUE(qe::check_mesh(m).empty());
  ASSERT_EQ(m.texcoord.size(), m.vertex_count());
  // Seam corners: one per ring at u = 1, and every pole corner (middle of its slice).
  // (a ring vertex at u = 0 has two u = 1 corners, in the bands below and above it).
  EXPECT_EQ(m.corner_texcoord.size(), size_t(2 * (spec.phislices - 1) + 2 * spec.thetaslices));
  draw::MeshBuffers b;
  draw::Tessellator t;
  t.build(m, b);
  // Copies: one per ring (its u = 1 column) and one per pole corner.
  EXPECT_EQ(b.positions.size(), m.vertex_count() + (spec.phislices - 1) + 2 * spec.thetaslices);
  ASSERT_EQ(b.texcoords.size(), b.positions.size());
  ASSERT_EQ(b.normals.size(), b.positions.size());
  const double du = 1.0 / spec.thetaslices;
  for (size_t i = 0; i < b.triangles.size(); i += 3) {
    float lo = 2, hi = -2;
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t o = b.triangles[i + k];
      const glm::dvec3 p(b.positions[o]);
      const glm::dvec2 uv(b.texcoords[o]);
      lo = std::min(lo, float(uv.x));
      hi = std::max(hi, float(uv.x));
      // v from the latitude, everywhere; u from the longitude off the poles.
      EXPECT_NEAR(uv.y, (std::asin(std::clamp(p.z / spec.radius, -1.0, 1.0)) + kPi / 2) / kPi, 1e-6);
      if (std::abs(std::abs(p.z) - spec.radius) > 1e-9) {
        double u = std::atan2(p.y, p.x) / (2 * kPi);
        if (u < 0) u += 1;
        if (uv.x > 0.999 && u < 0.001) u = 1.0;  // the seam column's copy
        EXPECT_NEAR(uv.x, u, 1e-6);
      }
    }
    EXPECT_LE(hi - lo, du + 1e-6) << "a triangle spans the seam";
  }
  // The copies share their source's normal: no seam in the shading.
  for (size_t o = m.vertex_count(); o < b.positions.size(); ++o) {
    bool found = false;
    for (size_t v = 0; v < m.vertex_count() && !found; ++v)
      found = b.positions[v] == b.positions[o] && glm::length(b.normals[v] - b.normals[o]) < 1e-6f;
    EXPECT_TRUE(found) << "copy " << o;
  }
}

TEST(Texcoords, TextureDomainMapsTheUnitSquare) {
  algo::SphereSpec spec;
  algo::Revolution rev = algo::sphere_revolution(spec);
  rev.texture = geom::TextureDomain::rectangle({2, 3, 0}, {4, 7, 0});  // texture (2 3) (4 7)
  qe::Mesh m;
  algo::build_revolution(rev, m);
  glm::dvec3 lo(1e9), hi(-1e9);
  for (const glm::dvec3& t : m.texcoord) {
    lo = glm::min(lo, t);
    hi = glm::max(hi, t);
  }
  for (const auto& [e, t] : m.corner_texcoord) {
    lo = glm::min(lo, t);
    hi = glm::max(hi, t);
  }
  EXPECT_NEAR(lo.x, 2, 1e-12);
  EXPECT_NEAR(lo.y, 3, 1e-12);
  EXPECT_NEAR(hi.x, 4, 1e-12);
  EXPECT_NEAR(hi.y, 7, 1e-12);
  const geom::TextureDomain quad{{0, 0, 0}, {2, 0, 0}, {3, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(quad.map(0.5, 1.0), glm::dvec3(1.5, 1, 0));
  EXPECT_EQ(quad.map(1.0, 0.5), glm::dvec3(2.5, 0.5, 0));
}

TEST(Texcoords, ClosedSweepHasSeamsAlongBothDirections) {
  // A circle of 8 swept round a closed square path of 4 samples: a torus-like mesh.
  const algo::CrossSection cs = algo::circle_cross_section(0.1, 8);
  std::vector<glm::dvec3> path = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  algo::SweepInput in;
  in.path = path;
  in.closed_path = true;
  in.set_section(cs);
  algo::Sweeper sw;
  const algo::SweepResult r = sw.rebuild(in, {});
  ASSERT_TRUE(r.ok);
  const qe::Mesh& m = sw.mesh();
  ASSERT_TRUE(qe::check_mesh(m).empty());
  ASSERT_EQ(m.texcoord.size(), m.vertex_count());
  draw::MeshBuffers b;
  draw::Tessellator t;
  t.build(m, b);
  // Copies: the u = 1 column (4 rings) and the v = 1 ring (8 points), (1, 1) once more.
  EXPECT_EQ(b.positions.size(), m.vertex_count() + 4 + 8 + 1);
  // Every quad's corners span exactly one step of u and one of v.
  for (size_t i = 0; i < b.triangles.size(); i += 3) {
    glm::vec2 lo(2), hi(-2);
    for (size_t k = 0; k < 3; ++k) {
      lo = glm::min(lo, b.texcoords[b.triangles[i + k]]);
      hi = glm::max(hi, b.texcoords[b.triangles[i + k]]);
    }
    EXPECT_NEAR(hi.x - lo.x, 1.0 / 8, 1e-6);
    EXPECT_NEAR(hi.y - lo.y, 1.0 / 4, 1e-6);
  }
}
