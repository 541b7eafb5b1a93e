// What controlpoints feed the sweep algorithm: the tilt (rx, ry) against an explicit
// rotation matrix Rz(theta) Ry(ry) Rx(rx), key sections blended per ring (and wrapping
// on a closed path), caps at the carried section's centroid, position-only updates,
// and bad key input as errors.
#include <gtest/gtest.h>

#include <glm/mat3x3.hpp>

#include "sweep_test_util.h"

namespace {

using namespace slv;
using glm::dvec2;
using glm::dvec3;
using test::kPi;

constexpr double kDeg = kPi / 180;

// Rotations about the frame's axes, as matrices acting on (x, y, z) = (n, b, t) coordinates.
glm::dmat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return glm::dmat3(1, 0, 0, 0, c, s, 0, -s, c);  // columns
}
glm::dmat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return glm::dmat3(c, 0, -s, 0, 1, 0, s, 0, c);
}
glm::dmat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return glm::dmat3(c, s, 0, -s, c, 0, 0, 0, 1);
}

void expect_near(const dvec3& a, const dvec3& b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

algo::SweepResult sweep_tilted(std::span<const dvec3> path, const algo::CrossSection& cs,
                               std::span<const dvec2> tilt, qe::Mesh& m) {
  algo::SweepInput in;
  in.path = path;
  in.set_section(cs);
  in.tilt = tilt;
  return algo::sweep(in, {}, m);
}

TEST(SweepControls, TiltIsRzRyRxInTheFrame) {
  const test::Path h = test::helix(40, 1.0);
  const algo::CrossSection cs = algo::circle_cross_section(0.3, 7);
  const size_t ns = h.p.size(), nc = cs.points.size();
  std::vector<dvec2> tilt(ns), scale(ns);
  std::vector<double> rot(ns);
  for (size_t i = 0; i < ns; ++i) {
    tilt[i] = {30.0 + i, -40.0 + 2.0 * i};  // rx, ry: 30..69 and -40..38 degrees
    rot[i] = 50.0 - i;
    scale[i] = {1.0 + 0.01 * i, 0.5};
  }
  algo::SweepInput in;
  in.path = h.p;
  in.tangents = h.t;
  in.set_section(cs);
  in.tilt = tilt;
  in.rotation = rot;
  in.scale = scale;
  algo::SweepOptions o;
  o.azimuth = 10;
  algo::Sweeper sw;
  const algo::SweepResult r = sw.rebuild(in, o);
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(test::has_message(r.warnings, "tilts"));
  for (size_t i = 0; i < ns; ++i) {
    const algo::SweepFrame& f = sw.frames().frames[i];
    const glm::dmat3 frame(f.n, f.b, f.t);
    const glm::dmat3 R = rot_z((10 + rot[i]) * kDeg) * rot_y(tilt[i].y * kDeg) * rot_x(tilt[i].x * kDeg);
    for (size_t j = 0; j < nc; ++j) {
      const dvec3 local(scale[i].x * cs.points[j].x, scale[i].y * cs.points[j].y, 0);
      expect_near(sw.mesh().position[i * nc + j], h.p[i] + frame * (R * local), 1e-12,
                  "ring " + std::to_string(i) + " point " + std::to_string(j));
    }
  }
  // The section plane's normal makes the angle acos(cos rx cos ry) with the tangent.
  const size_t i = 7, a = i * nc;
  const dvec3 nrm = glm::normalize(glm::cross(sw.mesh().position[a + 1] - sw.mesh().position[a],
                                              sw.mesh().position[a + 2] - sw.mesh().position[a]));
  EXPECT_NEAR(glm::dot(nrm, sw.frames().frames[i].t), std::cos(tilt[i].x * kDeg) * std::cos(tilt[i].y * kDeg), 1e-12);
}

TEST(SweepControls, TiltOfNinetyDegreesOrMoreIsWarned) {
  const test::Path arc = test::arc(5, 2.0, kPi / 2);
  const algo::CrossSection cs = algo::circle_cross_section(0.1, 8);
  std::vector<dvec2> tilt(5, dvec2(0));
  tilt[2] = {90, 0};
  tilt[3] = {0, 120};
  qe::Mesh m;
  const algo::SweepResult r = sweep_tilted(arc.p, cs, tilt, m);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(test::has_message(r.warnings, "by 90 degrees or more at 2 samples")) << r.warnings.size();
  EXPECT_EQ(m.vertex_count(), 40u);
}

// Two keys of 8 points: a circle and a 4-spoke star (also 8 points).
struct Keys {
  algo::CrossSection circle = algo::circle_cross_section(1.0, 8);
  algo::CrossSection star = algo::star_cross_section(0.4, 1.2, 4);
  std::vector<dvec2> both;
  Keys() {
    both = circle.points;
    both.insert(both.end(), star.points.begin(), star.points.end());
  }
};

TEST(SweepControls, KeySectionsBlendPerRing) {
  const test::Path line = {{{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 0, 4}}, {}};
  const Keys k;
  const std::vector<double> at = {0, 0.25, 0.5, 0.75, 1};
  algo::SweepInput in;
  in.path = line.p;
  in.set_section(k.circle);
  in.section_keys = k.both;
  in.section_at = at;
  algo::SweepOptions o;
  o.begin_cap = o.end_cap = true;
  algo::Sweeper sw;
  const algo::SweepResult r = sw.rebuild(in, o);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  const size_t nc = 8;
  for (size_t i = 0; i < 5; ++i) {
    const algo::SweepFrame& f = sw.frames().frames[i];
    for (size_t j = 0; j < nc; ++j) {
      const dvec2 q = k.circle.points[j] * (1 - at[i]) + k.star.points[j] * at[i];
      expect_near(sw.mesh().position[i * nc + j], line.p[i] + q.x * f.n + q.y * f.b, 1e-12,
                  "ring " + std::to_string(i) + " point " + std::to_string(j));
    }
  }
  // The star ends the tube: the last ring is the star (radii alternate 1.2 and 0.4).
  EXPECT_NEAR(glm::length(sw.mesh().position[4 * nc + 0] - line.p[4]), 1.2, 1e-12);
  EXPECT_NEAR(glm::length(sw.mesh().position[4 * nc + 1] - line.p[4]), 0.4, 1e-12);
  EXPECT_EQ(sw.mesh().vertex_count(), 5 * nc + 2);
  // A key's points moving is a position update.
  std::vector<dvec2> moved = k.both;
  for (size_t j = nc; j < 2 * nc; ++j) moved[j] *= 0.5;
  in.section_keys = moved;
  const algo::SweepResult u = sw.update(in, o);
  ASSERT_TRUE(u.ok);
  EXPECT_FALSE(u.topology_changed);
  EXPECT_EQ(sw.stats().geometry_updates, 1u);
  EXPECT_NEAR(glm::length(sw.mesh().position[4 * nc + 0] - line.p[4]), 0.6, 1e-12);
  qe::Mesh fresh;
  ASSERT_TRUE(algo::sweep(in, o, fresh).ok);
  ASSERT_EQ(fresh.vertex_count(), sw.mesh().vertex_count());
  for (qe::Index v = 0; v < fresh.vertex_count(); ++v) EXPECT_EQ(fresh.position[v], sw.mesh().position[v]);
}

TEST(SweepControls, CapsSitAtTheCarriedSectionsCentroid) {
  const test::Path line = {{{0, 0, 0}, {0, 0, 1}, {0, 0, 2}}, {}};
  algo::CrossSection a = algo::circle_cross_section(0.5, 6);
  algo::CrossSection b = a;
  for (dvec2& p : b.points) p += dvec2(0.25, -0.5);  // the same circle, moved
  std::vector<dvec2> keys = a.points;
  keys.insert(keys.end(), b.points.begin(), b.points.end());
  const std::vector<double> at = {0, 0.5, 1};
  algo::SweepInput in;
  in.path = line.p;
  in.set_section(a);
  in.section_keys = keys;
  in.section_at = at;
  algo::SweepOptions o;
  o.begin_cap = o.end_cap = true;
  algo::Sweeper sw;
  ASSERT_TRUE(sw.rebuild(in, o).ok);
  const algo::SweepLayout& L = sw.topology().layout();
  const algo::SweepFrame& f = sw.frames().frames[2];
  expect_near(sw.mesh().position[L.begin_cap_vertex()], line.p[0], 1e-12, "begin cap");
  expect_near(sw.mesh().position[L.end_cap_vertex()], line.p[2] + 0.25 * f.n - 0.5 * f.b, 1e-12, "end cap");
  EXPECT_EQ(long(sw.mesh().vertex_count()) - long(L.edge_count()) + long(L.facet_count()), 2);
}

TEST(SweepControls, KeysWrapRoundAClosedPath) {
  const test::Path loop = test::ring(8, 2.0);
  const Keys k;
  // u over [0, 2): the last rings blend the star back into the circle.
  std::vector<double> at;
  for (size_t i = 0; i < 8; ++i) at.push_back(2.0 * double(i) / 8);
  algo::SweepInput in;
  in.path = loop.p;
  in.tangents = loop.t;
  in.closed_path = true;
  in.set_section(k.circle);
  in.section_keys = k.both;
  in.section_at = at;
  algo::Sweeper sw;
  const algo::SweepResult r = sw.rebuild(in, {});
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.closing_error, 1e-12);  // back at the circle where it started
  const size_t nc = 8;
  const algo::SweepFrame& f = sw.frames().frames[7];  // u = 1.75: star 0.25, circle 0.75
  for (size_t j = 0; j < nc; ++j) {
    const dvec2 q = k.star.points[j] * 0.25 + k.circle.points[j] * 0.75;
    double c, s;
    c = std::cos(r.closing_correction * kDeg * sw.frames().arc_length[7] / sw.frames().length);
    s = std::sin(r.closing_correction * kDeg * sw.frames().arc_length[7] / sw.frames().length);
    const dvec3 u = c * f.n + s * f.b, v = c * f.b - s * f.n;
    expect_near(sw.mesh().position[7 * nc + j], loop.p[7] + q.x * u + q.y * v, 1e-12, "point " + std::to_string(j));
  }
  const algo::SweepLayout& L = sw.topology().layout();
  EXPECT_EQ(long(sw.mesh().vertex_count()) - long(L.edge_count()) + long(L.facet_count()), 0);
}

TEST(SweepControls, AKeyWoundTheOtherWayIsWarned) {
  const test::Path arc = test::arc(4, 2.0, kPi / 2);
  const algo::CrossSection cs = algo::circle_cross_section(0.1, 6);
  std::vector<dvec2> keys = cs.points;
  for (size_t j = 0; j < 6; ++j) keys.push_back(cs.points[5 - j]);  // clockwise
  const std::vector<double> at = {0, 0.3, 0.6, 1};
  algo::SweepInput in;
  in.path = arc.p;
  in.set_section(cs);
  in.section_keys = keys;
  in.section_at = at;
  qe::Mesh m;
  const algo::SweepResult r = algo::sweep(in, {}, m);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(test::has_message(r.warnings, "1 key cross-sections wind the other way"));
}

TEST(SweepControls, BadKeysAreErrors) {
  const test::Path arc = test::arc(4, 2.0, kPi / 2);
  const algo::CrossSection cs = algo::circle_cross_section(0.1, 6);
  std::vector<dvec2> keys = cs.points;
  keys.insert(keys.end(), cs.points.begin(), cs.points.end());
  const std::vector<dvec2> partial(keys.begin(), keys.end() - 1);
  const std::vector<double> at = {0, 0.3, 0.6, 1}, short_at = {0, 1}, beyond = {0, 0.5, 1, 2.5};
  std::vector<dvec2> nan_keys = keys;
  nan_keys[3].x = std::nan("");
  struct Case {
    std::span<const dvec2> keys;
    std::span<const double> at;
    const char* message;
  };
  const Case cases[] = {{partial, at, "not whole sections"},
                        {keys, short_at, "2 section_at values for 4 samples"},
                        {{}, at, "section_at is given without key sections"},
                        {keys, beyond, "outside [0, 2]"},
                        {nan_keys, at, "a key section point is not finite"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.message);
    algo::SweepInput in;
    in.path = arc.p;
    in.set_section(cs);
    in.section_keys = c.keys;
    in.section_at = c.at;
    qe::Mesh m;
    const algo::SweepResult r = algo::sweep(in, {}, m);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(test::has_message(r.errors, c.message));
    EXPECT_EQ(m.vertex_count(), 0u);
  }
  std::vector<dvec2> tilt(3, dvec2(0));  // not one per sample
  qe::Mesh m;
  const algo::SweepResult r = sweep_tilted(arc.p, cs, tilt, m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(test::has_message(r.errors, "tilt: 3 values for 4 samples"));
}

}  // namespace
