// Sweep topology: exact vertex, edge and facet counts in every combination of open and
// closed path and section, caps and mesh type; Euler characteristics; a consistent,
// outward orientation (nothing flipped by the builder); the cross-section generators.
#include <gtest/gtest.h>

#include <tuple>

#include "quadedge/checks.h"
#include "sweep_test_util.h"

namespace {

using namespace slv;
using algo::SweepMeshType;
using test::kPi;

struct Combo {
  bool closed_path, closed_section, begin_cap, end_cap;
  SweepMeshType type;
};

std::string name(const Combo& c) {
  return std::string(c.closed_path ? "closedpath" : "openpath") + (c.closed_section ? "_closedsec" : "_opensec") +
         (c.begin_cap ? "_begincap" : "") + (c.end_cap ? "_endcap" : "") +
         (c.type == SweepMeshType::Triangles ? "_tri" : "_quad");
}

std::vector<Combo> all_combos() {
  std::vector<Combo> v;
  for (bool cp : {false, true})
    for (bool cs : {false, true})
      for (bool bc : {false, true})
        for (bool ec : {false, true})
          for (SweepMeshType t : {SweepMeshType::Triangles, SweepMeshType::Quadrilaterals})
            v.push_back({cp, cs, bc, ec, t});
  return v;
}

constexpr uint32_t kSamples = 7, kPoints = 6;

// A path of kSamples samples: an open helix turn, or a closed ring.
test::Path combo_path(bool closed) { return closed ? test::ring(kSamples, 1.0) : test::helix(kSamples, 1.0, 1.0, 0.3); }

// kPoints section points: a 6-gon of radius 0.2, or (open) 6 points of a half circle,
// counter-clockwise.
std::vector<glm::dvec2> combo_section(bool closed) {
  std::vector<glm::dvec2> s;
  for (uint32_t j = 0; j < kPoints; ++j) {
    const double a = closed ? 2 * kPi * j / kPoints : kPi * j / (kPoints - 1);
    s.push_back({0.2 * std::cos(a), 0.2 * std::sin(a)});
  }
  return s;
}

class SweepCounts : public ::testing::TestWithParam<Combo> {};

TEST_P(SweepCounts, CountsEulerOrientation) {
  const Combo c = GetParam();
  const test::Path path = combo_path(c.closed_path);
  const std::vector<glm::dvec2> sec = combo_section(c.closed_section);
  algo::SweepInput in;
  in.path = path.p;
  in.closed_path = c.closed_path;
  in.section = sec;
  in.closed_section = c.closed_section;
  algo::SweepOptions o;
  o.begin_cap = c.begin_cap;
  o.end_cap = c.end_cap;
  o.mesh_type = c.type;
  algo::Sweeper sw;
  const algo::SweepResult r = sw.rebuild(in, o);
  ASSERT_TRUE(r.ok);
  const bool caps_apply = !c.closed_path && c.closed_section;
  EXPECT_EQ(test::has_message(r.warnings, "caps do not apply"), (c.begin_cap || c.end_cap) && !caps_apply);

  // Expected counts, written out.
  const size_t ns = kSamples, nc = kPoints;
  const size_t strips = c.closed_path ? ns : ns - 1;
  const size_t sedges = c.closed_section ? nc : nc - 1;
  const size_t caps = caps_apply ? size_t(c.begin_cap) + size_t(c.end_cap) : 0;
  const bool tri = c.type == SweepMeshType::Triangles;
  const size_t V = ns * nc + caps;
  const size_t E = ns * sedges + strips * nc + (tri ? strips * sedges : 0) + caps * nc;
  const size_t F = strips * sedges * (tri ? 2 : 1) + caps * nc;

  const qe::Mesh& m = sw.mesh();
  EXPECT_EQ(m.vertex_count(), V);
  EXPECT_EQ(m.edge_count(), E);
  EXPECT_EQ(m.facet_count(), F);
  const algo::SweepLayout& L = sw.topology().layout();
  EXPECT_EQ(L.vertex_count(), V);
  EXPECT_EQ(L.edge_count(), E);
  EXPECT_EQ(L.facet_count(), F);

  EXPECT_TRUE(qe::check_mesh(m).empty());
  const qe::BuildReport& rep = sw.build_report();
  EXPECT_TRUE(rep.ok()) << rep.summary();
  EXPECT_TRUE(rep.flipped_facets.empty());

  // Euler characteristic of the surface with boundary (facets only) and boundaries.
  long chi;
  size_t holes, boundary;
  if (c.closed_path && c.closed_section) {
    chi = 0, holes = 0, boundary = 0;  // a torus
  } else if (c.closed_path) {
    chi = 0, holes = 2, boundary = 2 * ns;  // an annulus (a closed ribbon)
  } else if (c.closed_section) {
    chi = long(caps), holes = 2 - caps, boundary = (2 - caps) * nc;  // cylinder, cup, sphere
  } else {
    chi = 1, holes = 1, boundary = 2 * sedges + 2 * strips;  // a disk (an open ribbon)
  }
  EXPECT_EQ(qe::euler_characteristic(m, false), chi);
  const qe::Topology topo = qe::topology(m);
  EXPECT_EQ(topo.holes, holes);
  EXPECT_EQ(topo.boundary_edges, boundary);
  EXPECT_EQ(topo.components.size(), 1u);

  // Outward: side facets face away from the path, caps away from the tube.
  const auto& soup = sw.topology().soup();
  const std::vector<glm::dvec3>& pos = m.position;
  for (size_t f = 0; f < soup.facet_count(); ++f) {
    const uint32_t* vs = soup.facet_vertices.data() + soup.facet_start[f];
    const size_t n = soup.facet_start[f + 1] - soup.facet_start[f];
    const glm::dvec3 nrm = test::facet_normal(pos, vs, n);
    glm::dvec3 centroid(0);
    bool cap = false;
    for (size_t k = 0; k < n; ++k) {
      centroid += pos[vs[k]] / double(n);
      if (vs[k] >= ns * nc) cap = true;
    }
    const uint32_t ring = vs[0] / kPoints;  // a side facet starts at its ring-i corner
    if (cap) {
      const bool begin = vs[0] == L.begin_cap_vertex() && c.begin_cap;
      const size_t i = begin ? 0 : ns - 1;
      const glm::dvec3 t = path.t[i];
      EXPECT_GT(glm::dot(nrm, t) * (begin ? -1 : 1), 0) << "cap facet " << f;
    } else {
      const glm::dvec3 mid = c.closed_path && ring == ns - 1 ? (path.p[ns - 1] + path.p[0]) / 2.0
                                                              : (path.p[ring] + path.p[ring + 1]) / 2.0;
      EXPECT_GT(glm::dot(nrm, centroid - mid), 0) << "side facet " << f;
    }
  }
  if (topo.boundary_edges == 0) {
    EXPECT_GT(test::signed_volume(m), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(AllCombinations, SweepCounts, ::testing::ValuesIn(all_combos()),
                         [](const auto& info) { return name(info.param); });

// A few counts as plain numbers (7 samples, 6 section points).
TEST(SweepCounts, Numbers) {
  auto counts = [](bool cp, bool cs, bool caps, SweepMeshType t) {
    algo::SweepLayout L;
    L.samples = 7;
    L.section_points = 6;
    L.closed_path = cp;
    L.closed_section = cs;
    L.begin_cap = L.end_cap = caps;
    L.mesh_type = t;
    qe::Mesh m;
    std::vector<glm::dvec3> pos(L.vertex_count());
    for (size_t i = 0; i < pos.size(); ++i) pos[i] = {double(i), double(i * i % 7), double(i % 3)};
    algo::SweepTopology topo(L);
    topo.build(pos, m);
    return std::make_tuple(m.vertex_count(), m.edge_count(), m.facet_count());
  };
  EXPECT_EQ(counts(false, true, true, SweepMeshType::Quadrilaterals), std::make_tuple(44, 90, 48));
  EXPECT_EQ(counts(false, true, true, SweepMeshType::Triangles), std::make_tuple(44, 126, 84));
  EXPECT_EQ(counts(false, true, false, SweepMeshType::Quadrilaterals), std::make_tuple(42, 78, 36));
  EXPECT_EQ(counts(true, true, false, SweepMeshType::Triangles), std::make_tuple(42, 126, 84));
  EXPECT_EQ(counts(true, true, false, SweepMeshType::Quadrilaterals), std::make_tuple(42, 84, 42));
  EXPECT_EQ(counts(false, false, false, SweepMeshType::Quadrilaterals), std::make_tuple(42, 71, 30));
  EXPECT_EQ(counts(true, false, false, SweepMeshType::Triangles), std::make_tuple(42, 112, 70));
}

// Torus-like and sphere-like Euler characteristics with the holes counted.
TEST(SweepCounts, EulerTorusAndSphere) {
  const test::Path closed = test::ring(40, 1.0), open = test::helix(40, 1.5);
  const algo::CrossSection cs = algo::circle_cross_section(0.2, 12);
  for (SweepMeshType t : {SweepMeshType::Triangles, SweepMeshType::Quadrilaterals}) {
    algo::SweepInput in;
    in.set_section(cs);
    algo::SweepOptions o;
    o.mesh_type = t;
    qe::Mesh m;
    in.path = closed.p;
    in.closed_path = true;
    ASSERT_TRUE(algo::sweep(in, o, m).ok);
    EXPECT_EQ(qe::euler_characteristic(m), 0);  // torus: V - E + F = 0, no boundary
    EXPECT_EQ(qe::topology(m).boundary_edges, 0u);
    EXPECT_EQ(qe::topology(m).genus, 1);
    in.path = open.p;
    in.closed_path = false;
    o.begin_cap = o.end_cap = true;
    ASSERT_TRUE(algo::sweep(in, o, m).ok);
    EXPECT_EQ(qe::euler_characteristic(m), 2);  // capped tube: a sphere
    EXPECT_EQ(qe::topology(m).boundary_edges, 0u);
    EXPECT_EQ(qe::topology(m).holes, 0u);
  }
}

// Clockwise sections and mirroring scales still face outward; `reverse` turns all in.
TEST(SweepOrientation, ClockwiseMirroredReversed) {
  const test::Path path = test::helix(30, 1.0);
  algo::CrossSection cs = algo::circle_cross_section(0.2, 8);
  std::vector<glm::dvec2> cw(cs.points.rbegin(), cs.points.rend());
  auto volume = [&](const std::vector<glm::dvec2>& sec, glm::dvec2 scale, bool reverse) {
    algo::SweepInput in;
    in.path = path.p;
    in.section = sec;
    in.closed_section = true;
    std::vector<glm::dvec2> sc(path.p.size(), scale);
    in.scale = sc;
    algo::SweepOptions o;
    o.begin_cap = o.end_cap = true;
    o.reverse = reverse;
    qe::Mesh m;
    algo::Sweeper s;
    const algo::SweepResult r = s.rebuild(in, o);
    EXPECT_TRUE(r.ok);
    EXPECT_TRUE(s.build_report().flipped_facets.empty());
    return test::signed_volume(s.mesh());
  };
  const double v = volume(cs.points, {1, 1}, false);
  EXPECT_GT(v, 0);
  // (The same surface numbered the other way: its quads fan differently, so the
  // volume of the non-planar quads differs a little.)
  EXPECT_NEAR(volume(cw, {1, 1}, false), v, 1e-3 * v);
  EXPECT_GT(volume(cs.points, {-1, 1}, false), 0);
  EXPECT_GT(volume(cw, {1, -1}, false), 0);
  EXPECT_NEAR(volume(cs.points, {1, 1}, true), -v, 1e-3 * v);
}

TEST(CrossSection, Generators) {
  const algo::CrossSection c = algo::circle_cross_section(2.0, 16);
  ASSERT_EQ(c.points.size(), 16u);
  EXPECT_TRUE(c.closed);
  EXPECT_NEAR(c.points[0].x, 2.0, 1e-15);
  EXPECT_NEAR(c.points[0].y, 0.0, 1e-15);
  EXPECT_GT(c.points[1].y, 0);  // counter-clockwise
  for (const auto& p : c.points) EXPECT_NEAR(std::hypot(p.x, p.y), 2.0, 1e-14);
  EXPECT_EQ(algo::circle_cross_section(1, 2).points.size(), 3u);
  EXPECT_FALSE(algo::circle_cross_section(1, 2).warnings.empty());

  const algo::CrossSection s = algo::star_cross_section(0.5, 1.0, 5);
  ASSERT_EQ(s.points.size(), 10u);
  EXPECT_TRUE(s.closed);
  for (size_t j = 0; j < 10; ++j) {
    EXPECT_NEAR(std::hypot(s.points[j].x, s.points[j].y), j % 2 ? 0.5 : 1.0, 1e-14);
    EXPECT_NEAR(std::atan2(s.points[j].y, s.points[j].x), std::remainder(kPi * j / 5, 2 * kPi), 1e-14);
  }

  const std::vector<glm::dvec3> rect = {{0.1, 1, 0}, {-0.1, 1, 0}, {-0.1, -1, 0}, {0.1, -1, 0}, {0.1, 1, 0}};
  const algo::CrossSection r = algo::polyline_cross_section(std::span<const glm::dvec3>(rect));
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.points.size(), 4u);
  const std::vector<glm::dvec2> rib = {{2, 0}, {0, 0}};
  const algo::CrossSection o = algo::polyline_cross_section(std::span<const glm::dvec2>(rib));
  EXPECT_FALSE(o.closed);
  EXPECT_EQ(o.points.size(), 2u);
}

}  // namespace
