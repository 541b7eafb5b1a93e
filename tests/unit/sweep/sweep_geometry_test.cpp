// Sweep geometry: azimuth, twist, rotation and scale measured on the output; a closed
// sweep with symmetry closing without a seam; the position-only update against a fresh
// build; degenerate input reported, never crashing.
#include <gtest/gtest.h>

#include "quadedge/checks.h"
#include "sweep_test_util.h"

namespace {

using namespace slv;
using glm::dvec2;
using glm::dvec3;
using test::kPi;

// The angle (degrees) of v - p about the tangent, counter-clockwise from N towards B.
double angle_deg(const dvec3& v, const dvec3& p, const dvec3& N, const dvec3& B) {
  return std::atan2(glm::dot(v - p, B), glm::dot(v - p, N)) * 180 / kPi;
}

TEST(SweepGeometry, AzimuthTwistRotationScaleMeasured) {
  // A quarter circle of radius 2 in z = 0: its rotation-minimising frame is its Frenet
  // frame, N = (-cos u, -sin u, 0) (towards the centre), B = (0, 0, 1).
  const size_t ns = 49;
  const test::Path arc = test::arc(ns, 2.0, kPi / 2);
  const algo::CrossSection cs = algo::circle_cross_section(0.1, 8);
  std::vector<double> rot(ns);
  std::vector<dvec2> scale(ns, dvec2(1));
  for (size_t i = 0; i < ns; ++i) rot[i] = 20.0 * double(i) / double(ns - 1);
  scale[ns - 1] = {2.0, 0.5};
  for (bool rmf : {true, false}) {
    algo::SweepInput in;
    in.path = arc.p;
    in.tangents = arc.t;
    in.set_section(cs);
    algo::SweepOptions o;
    o.minimize_torsion = rmf;
    o.azimuth = 30;
    o.twist = 90;
    qe::Mesh m;
    ASSERT_TRUE(algo::sweep(in, o, m).ok);
    auto frame = [&](size_t i, dvec3& N, dvec3& B) {
      const double u = kPi / 2 * double(i) / double(ns - 1);
      N = {-std::cos(u), -std::sin(u), 0};
      B = {0, 0, 1};
    };
    dvec3 N, B;
    frame(0, N, B);
    EXPECT_NEAR(angle_deg(m.position[0], arc.p[0], N, B), 30, 1e-9);
    frame(24, N, B);
    EXPECT_NEAR(angle_deg(m.position[24 * 8], arc.p[24], N, B), 30 + 90 * 24.0 / 48, 1e-9);  // by arc length
    frame(ns - 1, N, B);
    EXPECT_NEAR(angle_deg(m.position[(ns - 1) * 8], arc.p[ns - 1], N, B), 120, 1e-9);
    // With the controlpoints' rotation and scale: rotation adds, scale is applied in
    // the section's axes before the rotation (vertex 0 is (0.1, 0): length 0.1 * 2).
    in.rotation = rot;
    in.scale = scale;
    ASSERT_TRUE(algo::sweep(in, o, m).ok);
    EXPECT_NEAR(angle_deg(m.position[(ns - 1) * 8], arc.p[ns - 1], N, B), 140, 1e-9);
    EXPECT_NEAR(glm::length(m.position[(ns - 1) * 8] - arc.p[ns - 1]), 0.2, 1e-12);
    EXPECT_NEAR(glm::length(m.position[(ns - 1) * 8 + 2] - arc.p[ns - 1]), 0.05, 1e-12);  // (0, 0.1)
  }
}

// For every strip, the largest shear of its longitudinal edges: the part of edge
// (i, j) -> (i+1, j') off the path chord. A seam shows as one strip sheared far more.
std::vector<double> strip_shear(const qe::Mesh& m, const std::vector<dvec3>& path, uint32_t nc) {
  const size_t ns = path.size();
  std::vector<double> shear(ns, 0);
  for (size_t i = 0; i < ns; ++i) {
    const size_t next = (i + 1) % ns;
    const dvec3 chord = path[next] - path[i];
    for (uint32_t j = 0; j < nc; ++j) {
      const qe::Index v = qe::Index(i * nc + j);
      int found = 0;
      for (qe::QEdge e : qe::onext_orbit(m, m.vertex_edge(v))) {
        const qe::Index w = m.dest(e);
        if (w / nc != next || w >= ns * nc) continue;
        // The longitudinal neighbour: of the two ring-(i+1) neighbours of a quad corner
        // the nearer one (the other is a diagonal in triangle meshes).
        ++found;
        const dvec3 d = m.position[w] - m.position[v] - chord;
        shear[i] = std::max(shear[i], glm::length(d));
      }
      EXPECT_EQ(found, 1) << "ring " << i << " vertex " << j;
    }
  }
  return shear;
}

TEST(SweepGeometry, ClosedSymmetricSweepClosesWithoutSeam) {
  const test::Path knot = test::trefoil(360);
  const algo::CrossSection star = algo::star_cross_section(0.1, 0.2, 5);
  algo::SweepInput in;
  in.path = knot.p;
  in.closed_path = true;
  in.set_section(star);
  algo::SweepOptions o;
  o.symmetry = 1;
  algo::Sweeper s1;
  const algo::SweepResult r1 = s1.rebuild(in, o);
  ASSERT_TRUE(r1.ok);
  o.symmetry = 5;
  algo::Sweeper s5;
  const algo::SweepResult r5 = s5.rebuild(in, o);
  ASSERT_TRUE(r5.ok);
  std::printf("trefoil RMF closing angle %.6f deg; correction %.6f (symmetry 1), %.6f (symmetry 5), shift %u\n",
              r1.closing_angle, r1.closing_correction, r5.closing_correction,
              s5.topology().layout().closing_shift);
  EXPECT_GT(std::abs(r1.closing_angle), 1.0);  // there is something to correct
  EXPECT_LE(std::abs(r1.closing_correction), 180 + 1e-9);
  EXPECT_LE(std::abs(r5.closing_correction), 36 + 1e-9);
  EXPECT_NEAR(std::remainder(r5.closing_correction - r1.closing_correction, 72.0), 0, 1e-9);
  for (const auto* s : {&s1, &s5}) {
    const qe::Mesh& m = s->mesh();
    EXPECT_TRUE(qe::check_mesh(m).empty());
    EXPECT_TRUE(s->build_report().ok());
    EXPECT_EQ(qe::topology(m).boundary_edges, 0u);
    EXPECT_EQ(qe::euler_characteristic(m), 0);
  }
  // The last ring carried round the loop is the first ring: no seam.
  EXPECT_LT(r1.closing_error, 1e-12);
  EXPECT_LT(r5.closing_error, 1e-12);
  EXPECT_FALSE(test::has_message(r5.warnings, "seam"));
  // And the closing strip is sheared no more than the others.
  for (const auto* s : {&s1, &s5}) {
    const std::vector<double> sh = strip_shear(s->mesh(), knot.p, 10);
    const double others = *std::max_element(sh.begin(), sh.end() - 1);
    EXPECT_LT(sh.back(), 1.5 * others + 1e-12) << "closing strip " << sh.back() << " others " << others;
  }
  // The measure sees a seam: the same positions joined with another closing shift.
  {
    algo::SweepLayout L = s5.topology().layout();
    L.closing_shift = (L.closing_shift + 2) % 10;
    algo::SweepTopology wrong(L);
    std::vector<dvec3> pos = s5.mesh().position;
    qe::Mesh m;
    wrong.build(pos, m);
    const std::vector<double> sh = strip_shear(m, knot.p, 10);
    const double others = *std::max_element(sh.begin(), sh.end() - 1);
    EXPECT_GT(sh.back(), 5 * others);
  }

  // Twist on a closed path: rounded to a multiple of 360/N, with a warning.
  o.symmetry = 1;
  o.twist = 100;
  algo::SweepResult rt = s1.update(in, o);
  EXPECT_NEAR(rt.twist_applied, 0, 1e-12);
  EXPECT_TRUE(test::has_message(rt.warnings, "rounded"));
  o.twist = 300;
  rt = s1.update(in, o);
  EXPECT_NEAR(rt.twist_applied, 360, 1e-12);
  EXPECT_LT(rt.closing_error, 1e-12);
  o.symmetry = 5;
  o.twist = 72;  // one step of the symmetry: the closing shift moves, a topology change
  rt = s5.update(in, o);
  EXPECT_TRUE(rt.topology_changed);
  EXPECT_LT(rt.closing_error, 1e-12);
  EXPECT_EQ(qe::topology(s5.mesh()).boundary_edges, 0u);
}

TEST(SweepGeometry, SymmetryThatTheSectionLacks) {
  const test::Path knot = test::trefoil(200);
  algo::SweepInput in;
  in.path = knot.p;
  in.closed_path = true;
  const algo::CrossSection c8 = algo::circle_cross_section(0.1, 8);
  in.set_section(c8);
  algo::SweepOptions o;
  o.symmetry = 5;  // does not divide 8: ignored
  qe::Mesh m;
  algo::SweepResult r = algo::sweep(in, o, m);
  EXPECT_TRUE(test::has_message(r.warnings, "does not divide"));
  EXPECT_LT(r.closing_error, 1e-12);
  // 10 points of no symmetry, told 5: a seam, reported.
  std::vector<dvec2> lumpy;
  for (int j = 0; j < 10; ++j) {
    const double a = 2 * kPi * j / 10, rad = 0.1 + 0.02 * j;
    lumpy.push_back({rad * std::cos(a), rad * std::sin(a)});
  }
  in.section = lumpy;
  // Any twist step moves the closing shift; a non-zero shift on a section without the
  // symmetry leaves a seam, which is measured and reported.
  int seams = 0;
  for (double twist : {0.0, 72.0, 144.0}) {
    o.twist = twist;
    algo::Sweeper s;
    r = s.rebuild(in, o);
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(qe::check_mesh(s.mesh()).empty());
    if (s.topology().layout().closing_shift != 0) {
      ++seams;
      EXPECT_GT(r.closing_error, 1e-3);
      EXPECT_TRUE(test::has_message(r.warnings, "seam"));
    } else {
      EXPECT_LT(r.closing_error, 1e-12);
    }
  }
  EXPECT_GE(seams, 1);
}

TEST(SweepGeometry, PositionUpdateEqualsFreshBuild) {
  const test::Path h = test::helix(2000, 3);
  const algo::CrossSection cs = algo::circle_cross_section(0.15, 32);
  algo::SweepInput in;
  in.path = h.p;
  in.set_section(cs);
  algo::SweepOptions o;
  o.begin_cap = o.end_cap = true;
  algo::Sweeper s;
  ASSERT_TRUE(s.rebuild(in, o).ok);
  const size_t edges = s.mesh().edge_count(), facets = s.mesh().facet_count();
  const std::vector<uint32_t> fv = s.topology().soup().facet_vertices;

  auto same_as_fresh = [&](const algo::SweepInput& input, const algo::SweepOptions& opt) {
    qe::Mesh fresh;
    ASSERT_TRUE(algo::sweep(input, opt, fresh).ok);
    ASSERT_EQ(fresh.position.size(), s.mesh().position.size());
    double d = 0;
    for (size_t i = 0; i < fresh.position.size(); ++i)
      d = std::max(d, glm::length(fresh.position[i] - s.mesh().position[i]));
    EXPECT_LT(d, 1e-12);
    algo::SweepLayout L;
    std::vector<dvec3> pos;
    ASSERT_TRUE(algo::sweep_geometry(input, opt, L, pos).ok);
    EXPECT_EQ(L, s.topology().layout());
    EXPECT_EQ(pos, s.mesh().position);
  };

  // A twist slider: positions only, frames kept.
  o.twist = 90;
  algo::SweepResult r = s.update(in, o);
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.topology_changed);
  EXPECT_EQ(s.stats().topology_builds, 1u);
  EXPECT_EQ(s.stats().geometry_updates, 1u);
  EXPECT_EQ(s.stats().frame_computations, 1u);
  EXPECT_EQ(s.mesh().edge_count(), edges);
  EXPECT_EQ(s.mesh().facet_count(), facets);
  EXPECT_EQ(s.topology().soup().facet_vertices, fv);
  EXPECT_TRUE(qe::check_mesh(s.mesh()).empty());
  same_as_fresh(in, o);

  // Azimuth, rotation, scale and a moved path: still positions only.
  o.azimuth = 45;
  std::vector<dvec3> moved = h.p;
  for (size_t i = 0; i < moved.size(); ++i) moved[i] = moved[i] * 1.1 + dvec3(0, 0, 0.001 * std::sin(0.01 * i));
  std::vector<double> rot(moved.size());
  std::vector<dvec2> sc(moved.size());
  for (size_t i = 0; i < moved.size(); ++i) {
    rot[i] = 0.05 * double(i);
    sc[i] = {1 + 0.5 * std::sin(0.003 * i), 1.2};
  }
  in.path = moved;
  in.rotation = rot;
  in.scale = sc;
  r = s.update(in, o);
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.topology_changed);
  EXPECT_EQ(s.stats().frame_computations, 2u);
  EXPECT_EQ(s.stats().topology_builds, 1u);
  same_as_fresh(in, o);
  o.minimize_torsion = false;
  r = s.update(in, o);
  EXPECT_FALSE(r.topology_changed);
  same_as_fresh(in, o);

  // A different count or mesh type is a topology change.
  o.mesh_type = algo::SweepMeshType::Triangles;
  r = s.update(in, o);
  EXPECT_TRUE(r.topology_changed);
  EXPECT_EQ(s.stats().topology_builds, 2u);
  same_as_fresh(in, o);
  const std::vector<dvec3> shorter(moved.begin(), moved.end() - 10);
  in.path = shorter;
  in.rotation = {};
  in.scale = {};
  r = s.update(in, o);
  EXPECT_TRUE(r.topology_changed);
  same_as_fresh(in, o);
}

TEST(SweepDegenerate, ErrorsEmptyTheMesh) {
  const test::Path h = test::helix(20);
  const algo::CrossSection cs = algo::circle_cross_section(0.1, 6);
  algo::Sweeper s;
  algo::SweepInput in;
  in.path = h.p;
  in.set_section(cs);
  ASSERT_TRUE(s.rebuild(in, {}).ok);

  auto expect_error = [&](const algo::SweepInput& bad, const algo::SweepOptions& o, const std::string& what) {
    const algo::SweepResult r = s.update(bad, o);
    EXPECT_FALSE(r.ok) << what;
    EXPECT_TRUE(test::has_message(r.errors, what)) << what;
    EXPECT_EQ(s.mesh().vertex_count(), 0u);
    qe::Mesh m;
    EXPECT_FALSE(algo::sweep(bad, o, m).ok);
    EXPECT_EQ(m.vertex_count(), 0u);
  };
  algo::SweepInput bad = in;
  const std::vector<dvec3> one(1, dvec3(0));
  bad.path = one;
  expect_error(bad, {}, "samples (at least 2");
  bad = in;
  const std::vector<dvec2> pt(1, dvec2(1, 0));
  bad.section = pt;
  expect_error(bad, {}, "points (at least 2");
  bad = in;
  const std::vector<dvec2> sc(5, dvec2(1));
  bad.scale = sc;
  expect_error(bad, {}, "scale: 5 values for 20 samples");
  bad = in;
  std::vector<dvec3> nan = h.p;
  nan[3].y = std::nan("");
  bad.path = nan;
  expect_error(bad, {}, "not finite");
  algo::SweepOptions o;
  o.twist = INFINITY;
  expect_error(in, o, "twist is not finite");

  // The next good call builds again.
  const algo::SweepResult r = s.update(in, {});
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.topology_changed);
  EXPECT_EQ(s.mesh().vertex_count(), 20u * 6u);
}

void expect_warning_and_sound(const algo::SweepInput& in, const algo::SweepOptions& o, const std::string& what) {
  algo::Sweeper s;
  const algo::SweepResult r = s.rebuild(in, o);
  EXPECT_TRUE(r.ok) << what;
  EXPECT_TRUE(test::has_message(r.warnings, what)) << what << ": got " << r.warnings.size() << " warnings";
  EXPECT_TRUE(test::all_finite(s.mesh().position)) << what;
  EXPECT_TRUE(qe::check_mesh(s.mesh()).empty()) << what;
  EXPECT_TRUE(s.build_report().flipped_facets.empty()) << what;
  EXPECT_EQ(s.mesh().vertex_count(), s.topology().layout().vertex_count());
}

TEST(SweepDegenerate, WarningsKeepAMesh) {
  const test::Path h = test::helix(20);
  const algo::CrossSection cs = algo::circle_cross_section(0.1, 6);
  algo::SweepInput in;
  in.path = h.p;
  in.set_section(cs);
  algo::SweepOptions caps;
  caps.begin_cap = caps.end_cap = true;

  std::vector<dvec3> rep = h.p;
  rep.insert(rep.begin() + 4, rep[4]);
  rep.insert(rep.begin(), rep[0]);
  algo::SweepInput a = in;
  a.path = rep;
  expect_warning_and_sound(a, caps, "repeated path samples");
  a.closed_path = true;
  expect_warning_and_sound(a, {}, "repeated path samples");

  const std::vector<dvec3> same(6, dvec3(1, 1, 1));
  a = in;
  a.path = same;
  expect_warning_and_sound(a, caps, "zero length");

  const algo::CrossSection zero = algo::circle_cross_section(0.0, 6);
  a = in;
  a.set_section(zero);
  expect_warning_and_sound(a, caps, "zero size");
  const std::vector<dvec2> dup = {{0.1, 0}, {0.1, 0}, {0, 0.1}, {-0.1, 0}, {0, -0.1}};
  a = in;
  a.section = dup;
  expect_warning_and_sound(a, caps, "zero-length edges");
  const std::vector<dvec2> flat = {{0.1, 0}, {0, 0}, {-0.1, 0}};
  a = in;
  a.section = flat;
  expect_warning_and_sound(a, {}, "zero area");

  std::vector<dvec2> sc(h.p.size(), dvec2(1));
  sc[5] = {0, 1};
  sc[9] = {-1, 1};
  a = in;
  a.scale = sc;
  expect_warning_and_sound(a, caps, "scale is zero at 1");
  expect_warning_and_sound(a, caps, "inside out");

  a = in;
  a.closed_path = true;
  expect_warning_and_sound(a, caps, "caps do not apply to a closed path");
  const std::vector<dvec2> two = {{0.1, 0}, {-0.1, 0}};
  a = in;
  a.section = two;
  a.closed_section = true;
  expect_warning_and_sound(a, {}, "closed cross-section of 2 points");
  const std::vector<dvec3> two_samples = {{0, 0, 0}, {1, 0, 0}};
  a = in;
  a.path = two_samples;
  a.closed_path = true;
  expect_warning_and_sound(a, caps, "closed path of 2 samples");

  // A C-shaped section: a cap fan from its centroid folds.
  std::vector<dvec2> c_shape;
  for (int j = 0; j <= 8; ++j) c_shape.push_back({std::cos(0.2 + 5.9 * j / 8), std::sin(0.2 + 5.9 * j / 8)});
  for (int j = 8; j >= 0; --j) c_shape.push_back({0.8 * std::cos(0.2 + 5.9 * j / 8), 0.8 * std::sin(0.2 + 5.9 * j / 8)});
  a = in;
  a.section = c_shape;
  a.closed_section = true;
  expect_warning_and_sound(a, caps, "not star-shaped");

  const std::vector<dvec3> back = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  a = in;
  a.path = back;
  expect_warning_and_sound(a, {}, "cusp");
}

TEST(SweepGeometry, MeshTypesShareThePositions) {
  const test::Path h = test::helix(50);
  const algo::CrossSection star = algo::star_cross_section(0.05, 0.1, 6);
  algo::SweepInput in;
  in.path = h.p;
  in.set_section(star);
  algo::SweepOptions o;
  o.begin_cap = o.end_cap = true;
  o.twist = 33;
  qe::Mesh q, t;
  ASSERT_TRUE(algo::sweep(in, o, q).ok);
  o.mesh_type = algo::SweepMeshType::Triangles;
  ASSERT_TRUE(algo::sweep(in, o, t).ok);
  EXPECT_EQ(q.position, t.position);
  EXPECT_NEAR(test::signed_volume(q), test::signed_volume(t), 1e-3 * test::signed_volume(q));
}

}  // namespace
