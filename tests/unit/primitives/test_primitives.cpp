// The primitives as meshes: exact vertex/edge/facet counts for given slice counts,
// closedness and Euler characteristic, the kernel's invariants, radii measured on the
// output, outward orientation (positive enclosed volume), partial sweeps open with the
// expected boundary, clamps, and position-only updates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "algorithms/primitives/primitives.h"
#include "quadedge/checks.h"
#include "quadedge/traverse.h"

using namespace slv;
using namespace slv::algo;

namespace {

struct Counts {
  size_t v = 0, e = 0, f = 0, boundary = 0;
  long chi = 0;
};

// Counts of a mesh, after checking it is a valid quad-edge mesh that needed no repair.
Counts counts(const PrimitiveResult& r, const qe::Mesh& m) {
  EXPECT_TRUE(r.report.ok()) << r.report.summary();
  std::vector<std::string> problems = qe::check_mesh(m);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  qe::Topology t = qe::topology(m);
  EXPECT_EQ(t.isolated_vertices, 0u);
  return {t.vertices, t.edges, t.facets, t.boundary_edges, qe::euler_characteristic(m, false)};
}

void expect_counts(const Counts& c, size_t v, size_t e, size_t f, size_t boundary, long chi) {
  EXPECT_EQ(c.v, v);
  EXPECT_EQ(c.e, e);
  EXPECT_EQ(c.f, f);
  EXPECT_EQ(c.boundary, boundary);
  EXPECT_EQ(c.chi, chi);
}

// The facets as (first vertex, fan) triangles: the volume they enclose, signed
// (positive when they face outward).
double signed_volume(const qe::Mesh& m) {
  qe::PolygonSoup s = qe::mesh_to_soup(m);
  double v = 0.0;
  for (size_t f = 0; f < s.facet_count(); ++f) {
    const uint32_t b = s.facet_start[f], n = s.facet_start[f + 1] - b;
    const glm::dvec3 p0 = s.positions[s.facet_vertices[b]];
    for (uint32_t k = 1; k + 1 < n; ++k) {
      const glm::dvec3 p1 = s.positions[s.facet_vertices[b + k]], p2 = s.positions[s.facet_vertices[b + k + 1]];
      v += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
    }
  }
  return v;
}

// Every facet's normal (Newell) dotted with `dir` is positive.
void expect_facing(const qe::Mesh& m, glm::dvec3 dir) {
  qe::PolygonSoup s = qe::mesh_to_soup(m);
  for (size_t f = 0; f < s.facet_count(); ++f) {
    const uint32_t b = s.facet_start[f], n = s.facet_start[f + 1] - b;
    glm::dvec3 nrm(0.0);
    for (uint32_t k = 0; k < n; ++k) {
      const glm::dvec3 p = s.positions[s.facet_vertices[b + k]], q = s.positions[s.facet_vertices[b + (k + 1) % n]];
      nrm += glm::cross(p, q);
    }
    EXPECT_GT(glm::dot(nrm, dir), 0.0) << "facet " << f;
  }
}

size_t facets_with(const qe::Mesh& m, uint32_t corners) {
  qe::PolygonSoup s = qe::mesh_to_soup(m);
  size_t n = 0;
  for (size_t f = 0; f < s.facet_count(); ++f) n += s.facet_start[f + 1] - s.facet_start[f] == corners;
  return n;
}

size_t sharp_edges(const qe::Mesh& m) {
  size_t n = 0;
  qe::for_each_live_edge(m, [&](qe::Index e) { n += e < m.edge_sharpness.size() && m.edge_sharpness[e] >= 10.0f; });
  return n;
}

double axis_distance(glm::dvec3 p) { return std::hypot(p.x, p.y); }

}  // namespace

// ---- sphere ------------------------------------------------------------------------

TEST(Sphere, FullSphereIsClosedWithPoleFans) {
  SphereSpec s;
  s.radius = 2.5;
  s.thetaslices = 16;
  s.phislices = 8;
  qe::Mesh m;
  PrimitiveResult r = sphere(s, m);
  EXPECT_TRUE(r.warnings.empty());
  // V = T(P-1) + 2, E = T(2P-1), F = TP: 2T triangles at the poles, the rest quads.
  expect_counts(counts(r, m), 16 * 7 + 2, 16 * 15, 16 * 8, 0, 2);
  EXPECT_EQ(facets_with(m, 3), 32u);
  EXPECT_EQ(facets_with(m, 4), 16u * 6);
  EXPECT_EQ(qe::topology(m).genus, 0);
  size_t poles = 0;
  for (const glm::dvec3& p : m.position) {
    EXPECT_NEAR(glm::length(p), 2.5, 1e-12);
    poles += axis_distance(p) < 1e-12;
  }
  EXPECT_EQ(poles, 2u);  // one vertex per pole, not a ring of coincident ones
  EXPECT_EQ(sharp_edges(m), 0u);
  const double vol = signed_volume(m);
  EXPECT_GT(vol, 0.85 * 4.0 / 3.0 * std::numbers::pi * 2.5 * 2.5 * 2.5);  // outward, and nearly the ball
  EXPECT_LT(vol, 4.0 / 3.0 * std::numbers::pi * 2.5 * 2.5 * 2.5);
}

TEST(Sphere, DefaultsAre16By8UnitSphere) {
  qe::Mesh m;
  PrimitiveResult r = sphere(SphereSpec{}, m);
  expect_counts(counts(r, m), 114, 240, 128, 0, 2);
  for (const glm::dvec3& p : m.position) EXPECT_NEAR(glm::length(p), 1.0, 1e-12);
}

TEST(Sphere, PartialThetaIsOpenAlongTwoMeridians) {
  SphereSpec s;
  s.thetamin = 0;
  s.thetamax = 90;
  s.thetaslices = 4;
  s.phislices = 4;
  qe::Mesh m;
  PrimitiveResult r = sphere(s, m);
  // 5 columns of 3 ring vertices, 2 poles; boundary: the two meridians of 4 edges.
  expect_counts(counts(r, m), 5 * 3 + 2, 4 * 3 + 5 * 4, 16, 8, 1);
  for (const glm::dvec3& p : m.position) {
    EXPECT_GE(p.x, -1e-12);
    EXPECT_GE(p.y, -1e-12);
  }
  EXPECT_GT(signed_volume(m), 0.0);
}

TEST(Sphere, HemisphereHasOnePoleAndAnEquatorBoundary) {
  SphereSpec s;
  s.phimin = 0;
  s.thetaslices = 8;
  s.phislices = 4;
  qe::Mesh m;
  PrimitiveResult r = sphere(s, m);
  expect_counts(counts(r, m), 8 * 4 + 1, 8 * 4 + 8 * 4, 32, 8, 1);
  EXPECT_EQ(facets_with(m, 3), 8u);
  for (const glm::dvec3& p : m.position) EXPECT_GE(p.z, -1e-12);
}

TEST(Sphere, SliceCountsAreClampedWithAWarning) {
  SphereSpec s;
  s.thetaslices = 1;
  s.phislices = 0;
  qe::Mesh m;
  PrimitiveResult r = sphere(s, m);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0], "thetaslices 1 is below 3; using 3");
  EXPECT_EQ(r.warnings[1], "phislices 0 is below 2; using 2");
  expect_counts(counts(r, m), 5, 9, 6, 0, 2);  // the triangular bipyramid
  s.thetaslices = 100000;
  s.phislices = 2;
  r = sphere(s, m);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "thetaslices 100000 is above 1024; using 1024");
  EXPECT_EQ(m.facet_count(), 2048u);
}

TEST(Sphere, BackwardsRangesKeepTheOutsideOut) {
  SphereSpec s;
  s.thetamin = 270;
  s.thetamax = 90;
  s.phimin = 60;
  s.phimax = -60;
  qe::Mesh m;
  PrimitiveResult r = sphere(s, m);
  Counts c = counts(r, m);
  EXPECT_GT(c.boundary, 0u);
  // Open, so no volume; but every facet faces away from the centre.
  qe::PolygonSoup soup = qe::mesh_to_soup(m);
  for (size_t f = 0; f < soup.facet_count(); ++f) {
    const uint32_t b = soup.facet_start[f];
    const glm::dvec3 p0 = soup.positions[soup.facet_vertices[b]], p1 = soup.positions[soup.facet_vertices[b + 1]],
                     p2 = soup.positions[soup.facet_vertices[b + 2]];
    EXPECT_GT(glm::dot(glm::cross(p1 - p0, p2 - p1), p0 + p1 + p2), 0.0);
  }
}

// ---- cylinder ----------------------------------------------------------------------

TEST(Cylinder, OpenTubeHasTwoBoundaryCircles) {
  CylinderSpec s;
  s.radius = 0.5;
  s.thetaslices = 16;
  qe::Mesh m;
  PrimitiveResult r = cylinder(s, m);
  expect_counts(counts(r, m), 32, 48, 16, 32, 0);
  EXPECT_EQ(facets_with(m, 4), 16u);
  for (const glm::dvec3& p : m.position) {
    EXPECT_NEAR(axis_distance(p), 0.5, 1e-12);
    EXPECT_TRUE(std::abs(p.z) < 1e-12 || std::abs(p.z - 1.0) < 1e-12) << p.z;
  }
}

TEST(Cylinder, CappedIsClosedWithSharpRims) {
  CylinderSpec s;
  s.radius = 2;
  s.zmin = -1;
  s.zmax = 3;
  s.thetaslices = 12;
  s.phislices = 3;
  s.begincap = s.endcap = true;
  qe::Mesh m;
  PrimitiveResult r = cylinder(s, m);
  // 4 rings of 12, 2 cap centres; 36 side quads, 2 fans of 12 triangles.
  expect_counts(counts(r, m), 4 * 12 + 2, 4 * 12 + 3 * 12 + 2 * 12, 36 + 24, 0, 2);
  EXPECT_EQ(qe::topology(m).genus, 0);
  EXPECT_EQ(sharp_edges(m), 24u);
  const double vol = signed_volume(m);
  EXPECT_GT(vol, 0.9 * std::numbers::pi * 4 * 4);
  EXPECT_LT(vol, std::numbers::pi * 4 * 4);
  for (const glm::dvec3& p : m.position) {
    EXPECT_GE(p.z, -1 - 1e-12);
    EXPECT_LE(p.z, 3 + 1e-12);
    const double d = axis_distance(p);
    EXPECT_TRUE(d < 1e-12 || std::abs(d - 2) < 1e-12) << d;
  }
}

TEST(Cylinder, OneCapLeavesOneBoundaryCircle) {
  CylinderSpec s;
  s.endcap = true;
  qe::Mesh m;
  PrimitiveResult r = cylinder(s, m);
  expect_counts(counts(r, m), 33, 16 * 2 + 16 + 16, 32, 16, 1);
}

TEST(Cylinder, CappedPartialSweepIsOpenAlongItsCut) {
  CylinderSpec s;
  s.thetamax = 180;
  s.thetaslices = 8;
  s.begincap = s.endcap = true;
  qe::Mesh m;
  PrimitiveResult r = cylinder(s, m);
  // 2 rings of 9, 2 centres; boundary: 2 vertical cut edges and the 4 cap radii.
  const Counts c = counts(r, m);
  EXPECT_EQ(c.v, 20u);
  EXPECT_EQ(c.f, 8u + 16u);
  EXPECT_EQ(c.boundary, 6u);
  EXPECT_EQ(c.chi, 1);
}

// ---- cone --------------------------------------------------------------------------

TEST(Cone, WholeConeHasOneApexVertexAndClosesWithItsBase) {
  ConeSpec s;
  s.radius = 1.5;
  s.height = 2;
  s.begincap = true;
  s.endcap = true;  // nothing to close at the apex
  s.thetaslices = 16;
  s.phislices = 2;
  qe::Mesh m;
  PrimitiveResult r = cone(s, m);
  // Rings at z = 0 and 1, the apex, the base centre: V = 2T + 2; F = T quads + 2T triangles.
  expect_counts(counts(r, m), 34, 16 + 2 * 16 + 16 + 16, 48, 0, 2);
  EXPECT_EQ(sharp_edges(m), 16u);  // the base rim
  size_t apex = 0;
  for (const glm::dvec3& p : m.position) {
    if (std::abs(p.z - 2) < 1e-12) {
      ++apex;
      EXPECT_LT(axis_distance(p), 1e-12);
    }
    // On the cone's surface (or the base centre).
    if (p.z > 1e-12 || axis_distance(p) > 1e-12) {
      EXPECT_NEAR(axis_distance(p), 1.5 * (1 - p.z / 2), 1e-12);
    }
  }
  EXPECT_EQ(apex, 1u);
  const double full = std::numbers::pi * 1.5 * 1.5 * 2 / 3;
  EXPECT_GT(signed_volume(m), 0.9 * full);
  EXPECT_LT(signed_volume(m), full);
}

TEST(Cone, OpenConeHasTheBaseCircleAsBoundary) {
  qe::Mesh m;
  PrimitiveResult r = cone(ConeSpec{}, m);
  expect_counts(counts(r, m), 17, 32, 16, 16, 1);
  EXPECT_EQ(facets_with(m, 3), 16u);
}

TEST(Cone, ZRangeCutsAFrustumThatCapsClose) {
  ConeSpec s;
  s.zmin = 0.25;
  s.zmax = 0.5;
  s.begincap = s.endcap = true;
  qe::Mesh m;
  PrimitiveResult r = cone(s, m);
  expect_counts(counts(r, m), 34, 16 * 2 + 16 + 32, 16 + 32, 0, 2);
  EXPECT_EQ(sharp_edges(m), 32u);
  for (const glm::dvec3& p : m.position) {
    EXPECT_GE(p.z, 0.25 - 1e-12);
    EXPECT_LE(p.z, 0.5 + 1e-12);
    if (axis_distance(p) > 1e-12) {
      EXPECT_NEAR(axis_distance(p), 1 - p.z, 1e-12);
    }
  }
  s.begincap = s.endcap = false;
  r = cone(s, m);
  expect_counts(counts(r, m), 32, 48, 16, 32, 0);
}

TEST(Cone, ZRangeIsClampedToTheCone) {
  ConeSpec s;
  s.zmin = -5;
  s.zmax = 2;  // beyond the apex: the whole cone
  qe::Mesh m;
  cone(s, m);
  for (const glm::dvec3& p : m.position) {
    EXPECT_GE(p.z, -1e-12);
    EXPECT_LE(p.z, 1 + 1e-12);
  }
  EXPECT_EQ(m.vertex_count(), 17u);
}

// ---- disk and ring -----------------------------------------------------------------

TEST(Disk, FanAndRingsFacingUp) {
  DiskSpec s;
  s.radius = 3;
  s.height = 0.5;
  s.phislices = 2;
  qe::Mesh m;
  PrimitiveResult r = disk(s, m);
  expect_counts(counts(r, m), 33, 64, 32, 16, 1);
  EXPECT_EQ(facets_with(m, 3), 16u);
  expect_facing(m, {0, 0, 1});
  double outer = 0;
  for (const glm::dvec3& p : m.position) {
    EXPECT_DOUBLE_EQ(p.z, 0.5);
    outer = std::max(outer, axis_distance(p));
  }
  EXPECT_NEAR(outer, 3, 1e-12);
}

TEST(Disk, PartialSweepIsAPieSlice) {
  DiskSpec s;
  s.thetamax = 90;
  s.thetaslices = 4;
  qe::Mesh m;
  PrimitiveResult r = disk(s, m);
  // The centre, 5 rim vertices, 4 triangles; boundary: 4 arcs and 2 radii.
  expect_counts(counts(r, m), 6, 9, 4, 6, 1);
  expect_facing(m, {0, 0, 1});
}

TEST(Ring, AnnulusBetweenItsRadii) {
  RingSpec s;
  s.innerradius = 0.5;
  s.outerradius = 2;
  s.phislices = 3;
  qe::Mesh m;
  PrimitiveResult r = ring(s, m);
  expect_counts(counts(r, m), 64, 64 + 48, 48, 32, 0);
  expect_facing(m, {0, 0, 1});
  for (const glm::dvec3& p : m.position) {
    EXPECT_GE(axis_distance(p), 0.5 - 1e-12);
    EXPECT_LE(axis_distance(p), 2 + 1e-12);
  }
}

// ---- torus -------------------------------------------------------------------------

TEST(Torus, FullTorusIsClosedGenusOne) {
  TorusSpec s;
  s.majorradius = 2;
  s.minorradius = 0.5;
  qe::Mesh m;
  PrimitiveResult r = torus(s, m);
  expect_counts(counts(r, m), 128, 256, 128, 0, 0);
  EXPECT_EQ(qe::topology(m).genus, 1);
  EXPECT_EQ(facets_with(m, 4), 128u);
  for (const glm::dvec3& p : m.position) EXPECT_NEAR(std::hypot(axis_distance(p) - 2, p.z), 0.5, 1e-12);
  const double full = 2 * std::numbers::pi * std::numbers::pi * 2 * 0.25;
  EXPECT_GT(signed_volume(m), 0.85 * full);
  EXPECT_LT(signed_volume(m), full);
}

TEST(Torus, CorpusBowIsAnOpenTube) {
  // TetraGen_5rim.slf: majorradius 2, thetamax 60, phislices 8, thetaslices 18.
  TorusSpec s;
  s.majorradius = 2;
  s.minorradius = 0.1;
  s.thetamax = 60;
  s.thetaslices = 18;
  s.phislices = 8;
  qe::Mesh m;
  PrimitiveResult r = torus(s, m);
  expect_counts(counts(r, m), 19 * 8, 18 * 8 + 19 * 8, 144, 16, 0);
  for (const glm::dvec3& p : m.position) {
    const double theta = std::atan2(p.y, p.x);
    EXPECT_GE(theta, -1e-9);
    EXPECT_LE(theta, std::numbers::pi / 3 + 1e-9);
  }
}

TEST(Torus, PartialPhiIsAnOpenBand) {
  TorusSpec s;
  s.phimin = 0;
  s.phimax = 180;  // the upper half of the tube
  s.phislices = 4;
  qe::Mesh m;
  PrimitiveResult r = torus(s, m);
  expect_counts(counts(r, m), 16 * 5, 16 * 5 + 16 * 4, 64, 32, 0);
  for (const glm::dvec3& p : m.position) EXPECT_GE(p.z, -1e-12);
}

// ---- topology and position updates -------------------------------------------------

TEST(Revolution, TopologyDependsOnCountsNotLengths) {
  SphereSpec a, b;
  b.radius = 0;
  b.phimin = -30;  // no south pole
  EXPECT_EQ(sphere_revolution(a).topology, [&] {
    SphereSpec c;
    c.radius = 7;
    return sphere_revolution(c).topology;
  }());
  EXPECT_FALSE(sphere_revolution(a).topology == sphere_revolution(b).topology);
  TorusSpec t1, t2;
  t2.thetamax = 359;
  EXPECT_FALSE(torus_revolution(t1).topology == torus_revolution(t2).topology);
  RingSpec r1, r2;
  r2.innerradius = 0;  // collapsed to the centre, still a ring's topology
  EXPECT_EQ(ring_revolution(r1).topology, ring_revolution(r2).topology);
}

TEST(Revolution, UpdateMovesVerticesOnly) {
  CylinderSpec s;
  s.begincap = s.endcap = true;
  qe::Mesh m;
  PrimitiveResult r = cylinder(s, m);
  const size_t edges = m.edge_count();
  s.radius = 3;
  s.zmax = 5;
  ASSERT_TRUE(update_revolution(cylinder_revolution(s), r.topology, m));
  EXPECT_EQ(m.edge_count(), edges);
  EXPECT_TRUE(qe::check_mesh(m).empty());
  qe::Mesh fresh;
  cylinder(s, fresh);
  ASSERT_EQ(fresh.position.size(), m.position.size());
  for (size_t i = 0; i < m.position.size(); ++i) EXPECT_EQ(m.position[i], fresh.position[i]);
  // A cap is topology: no update.
  s.endcap = false;
  EXPECT_FALSE(update_revolution(cylinder_revolution(s), r.topology, m));
  EXPECT_EQ(m.position[0], fresh.position[0]);
}

TEST(Revolution, NegativeLengthsReadAsZeroWithAWarning) {
  SphereSpec s;
  s.radius = -2;
  Revolution r = sphere_revolution(s);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "radius is negative; read as 0");
  qe::Mesh m;
  PrimitiveResult res = build_revolution(r, m);
  expect_counts(counts(res, m), 114, 240, 128, 0, 2);  // degenerate but whole
}
