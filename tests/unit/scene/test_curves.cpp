// The curve nodes as a scene builds them: sample and segment counts for given slices,
// moved control points as geometry updates (slices, order or point counts as topology),
// controlpoints in point lists, the line draw item in the inherited surface colour,
// the control overlays, and curves contributing no facets to containers.
#include <gtest/gtest.h>

#include "fake_engine.h"
#include "scene/nodes/bsplinecurve.h"
#include "scene/nodes/controlpoint.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {

const char* kPoints = R"(
point p0 (0 0 0) endpoint point p1 (1 2 0) endpoint point p2 ({ x2 } 2 0) endpoint
point p3 (3 0 0) endpoint point p4 (4 1 0) endpoint point p5 (5 0 1) endpoint
surface R color (1 0 0) endsurface
surface G color (0 1 0) endsurface
)";

const scene::GeometryNode& node(SceneFixture& fx, const std::string& id) {
  const scene::GeometryNode* g = fx.scene->find_geometry(id);
  if (!g) throw std::runtime_error("no node " + id);
  return *g;
}

size_t segments(const scene::GeometryNode& g) { return g.output().lines.points.size() / 2; }

// The curve draw items of a frame (those with lines).
std::vector<scene::DrawItem> curve_items(const scene::Frame& f) {
  std::vector<scene::DrawItem> out;
  for (const scene::DrawItem& it : f.windows.at(0).views.at(0).items)
    if (it.lines) out.push_back(it);
  return out;
}

}  // namespace

TEST(Curves, BSplineSamplesSlicesOverTheWholeCurve) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "bsplinecurve b order 4 controlpointlist (p0 p1 p2 p3 p4 p5) slices { s } endbsplinecurve\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  eng.vars["s"] = "7";
  fx.frame(&eng);
  const auto& b = node(fx, "b");
  // 6 points, order 4, uniform knots: 3 spans, 7 slices over all of them.
  EXPECT_EQ(b.stats().vertices, 8u);
  EXPECT_EQ(segments(b), 7u);
  EXPECT_EQ(b.stats().facets, 0u);
  EXPECT_EQ(b.output().lines.width_px, 2.0f);
  EXPECT_EQ(b.mesh(), nullptr);
  EXPECT_EQ(fx.diags.warning_count(), 0u) << fx.diags.format_all();
  EXPECT_EQ(b.stats().topology_builds, 1u);

  // Slices are topology.
  eng.vars["s"] = "3";
  fx.frame(&eng);
  EXPECT_EQ(segments(b), 3u);
  EXPECT_EQ(b.stats().topology_builds, 2u);
  EXPECT_EQ(b.stats().geometry_updates, 0u);
}

TEST(Curves, MovedControlPointIsAGeometryUpdate) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "bsplinecurve b controlpointlist (p0 p1 p2 p3 p4 p5) slices 4 endbsplinecurve\n"
          "beziercurve z controlpointlist (p0 p1 p2 p3) slices 10 endbeziercurve\n"
          "polyline l pointlist (p1 p2 p3) endpolyline\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  fx.frame(&eng);
  for (const char* id : {"b", "z", "l"}) {
    const auto& g = node(fx, id);
    EXPECT_EQ(g.stats().topology_builds, 1u) << id;
    EXPECT_EQ(g.stats().geometry_updates, 0u) << id;
  }
  const uint64_t tv = node(fx, "b").output().topology_version, gv = node(fx, "b").output().geometry_version;
  fx.frame(&eng);  // nothing changed
  EXPECT_EQ(node(fx, "b").output().geometry_version, gv);

  eng.vars["x2"] = "2.5";
  fx.frame(&eng);
  for (const char* id : {"b", "z", "l"}) {
    const auto& g = node(fx, id);
    EXPECT_EQ(g.stats().topology_builds, 1u) << id;
    EXPECT_EQ(g.stats().geometry_updates, 1u) << id;
  }
  EXPECT_EQ(node(fx, "b").output().topology_version, tv);
  EXPECT_GT(node(fx, "b").output().geometry_version, gv);
  EXPECT_EQ(segments(node(fx, "z")), 10u);
  EXPECT_EQ(segments(node(fx, "l")), 2u);
  // The polyline passes through the moved point.
  EXPECT_FLOAT_EQ(node(fx, "l").output().lines.points[1].x, 2.5f);
}

TEST(Curves, BezierAndPolylineCounts) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "beziercurve z controlpointlist (p0 p1 p2 p3 p4) slices 12 endbeziercurve\n"
          "beziercurve z5 controlpointlist (p0 p1 p2) endbeziercurve\n"
          "polyline l pointlist (p0 p1 p2 p3) closed 1 endpolyline\n"
          "polyline m pointlist (p0 p1 p2 p3) endpolyline\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  fx.frame(&eng);
  EXPECT_EQ(segments(node(fx, "z")), 12u);
  EXPECT_EQ(segments(node(fx, "z5")), 5u);  // default slices 5
  EXPECT_EQ(segments(node(fx, "l")), 4u);   // closed: back to p0
  EXPECT_EQ(segments(node(fx, "m")), 3u);
  const auto& l = node(fx, "l").output().lines.points;
  EXPECT_EQ(l.back(), l.front());
  // A Bezier curve interpolates its end controls.
  const auto& z = node(fx, "z").output().lines.points;
  EXPECT_EQ(z.front(), glm::vec3(0, 0, 0));
  EXPECT_EQ(z.back(), glm::vec3(4, 1, 0));
}

TEST(Curves, ClosedBSplineAndKnotList) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "bsplinecurve c order 3 controlpointlist (p0 p1 p2 p3) closed 1 slices 6 endbsplinecurve\n"
          "bsplinecurve k order 3 knotlist (0 0 0 1 2 2 2) controlpointlist (p0 p1 p3 p4) slices 5 endbsplinecurve\n"
          "bsplinecurve bad order 3 knotlist (0 1 2) controlpointlist (p0 p1 p3 p4) slices 5 endbsplinecurve\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  fx.frame(&eng);
  EXPECT_EQ(segments(node(fx, "c")), 6u);  // periodic
  const auto& c = node(fx, "c").output().lines.points;
  EXPECT_EQ(c.back(), c.front());
  EXPECT_EQ(segments(node(fx, "k")), 5u);  // clamped: the ends interpolated
  const auto& k = node(fx, "k").output().lines.points;
  EXPECT_EQ(k.front(), glm::vec3(0, 0, 0));
  EXPECT_EQ(k.back(), glm::vec3(4, 1, 0));
  EXPECT_EQ(segments(node(fx, "bad")), 5u);  // uniform instead, with a warning
  EXPECT_EQ(fx.located(Severity::Warning, "bsplinecurve bad: knotlist has 3 knots").size(), 1u)
      << fx.diags.format_all();
}

TEST(Curves, OrderAndPointCountAreTopology) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "bsplinecurve b order { k } controlpointlist (p0 p1 p2 p3 p4 p5) slices 2 endbsplinecurve\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  eng.vars["k"] = "4";
  fx.frame(&eng);
  const glm::vec3 mid4 = node(fx, "b").output().lines.points[1];
  eng.vars["k"] = "3";
  fx.frame(&eng);
  EXPECT_EQ(segments(node(fx, "b")), 2u);
  EXPECT_NE(node(fx, "b").output().lines.points[1], mid4);  // a quadratic now
  EXPECT_EQ(node(fx, "b").stats().topology_builds, 2u);
  EXPECT_EQ(node(fx, "b").stats().geometry_updates, 0u);
  // A point more, through slide create's path: the node is rebuilt from its statement.
  fx.scene->add(slf::parse_string("bsplinecurve b order 3 controlpointlist (p0 p1 p2 p3 p4 p5 p0) slices 2 "
                                  "endbsplinecurve",
                                  "t.slf", fx.files, fx.diags)
                    .statements.at(0));
  fx.frame(&eng);
  auto* b = static_cast<const scene::BSplineCurveNode*>(fx.scene->find_geometry("b"));
  EXPECT_EQ(b->controls().size(), 7u);
  EXPECT_EQ(b->stats().topology_builds, 1u);  // a new node
  EXPECT_EQ(segments(*b), 2u);
}

TEST(Curves, ControlPointsTakeTheirPointsPositionAndKeepTheirAttributes) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "controlpoint c2 point p2 scale (2 2 1) rotate(0 0 60) endcontrolpoint\n"
          "controlpoint c3 point p3 endcontrolpoint\n"
          "bsplinecurve b controlpointlist (p0 p1 c2 c3 p4) slices 4 endbsplinecurve\n"
          "polyline l pointlist (p0 c2) endpolyline\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  fx.frame(&eng);
  EXPECT_EQ(fx.diags.error_count(), 0u) << fx.diags.format_all();
  auto* c2 = static_cast<const scene::ControlPointNode*>(fx.scene->find("controlpoint", "c2"));
  ASSERT_NE(c2, nullptr);
  EXPECT_EQ(c2->position(), glm::dvec3(2, 2, 0));
  EXPECT_EQ(c2->scale(), glm::dvec3(2, 2, 1));
  EXPECT_EQ(c2->rotate(), glm::dvec3(0, 0, 60));
  auto* c3 = static_cast<const scene::ControlPointNode*>(fx.scene->find("controlpoint", "c3"));
  EXPECT_EQ(c3->scale(), glm::dvec3(1, 1, 1));  // defaults
  EXPECT_EQ(c3->rotate(), glm::dvec3(0, 0, 0));
  auto* b = static_cast<const scene::BSplineCurveNode*>(fx.scene->find_geometry("b"));
  ASSERT_EQ(b->controls().size(), 5u);
  EXPECT_EQ(b->controls()[2], glm::dvec3(2, 2, 0));
  ASSERT_EQ(b->control_nodes().size(), 5u);
  EXPECT_EQ(b->control_nodes()[0], nullptr);
  EXPECT_EQ(b->control_nodes()[2], c2);
  EXPECT_EQ(b->sample_parameters().size(), b->samples().size());
  EXPECT_EQ(segments(*b), 4u);
  EXPECT_FLOAT_EQ(node(fx, "l").output().lines.points[1].x, 2.0f);
  // Moving the controlpoint's point moves the curve: a geometry update.
  eng.vars["x2"] = "3";
  fx.frame(&eng);
  EXPECT_EQ(b->stats().geometry_updates, 1u);
  EXPECT_EQ(b->stats().topology_builds, 1u);
  EXPECT_FLOAT_EQ(node(fx, "l").output().lines.points[1].x, 3.0f);
}

TEST(Curves, UnknownPointsAreErrorsAtTheCurve) {
  SceneFixture fx;
  fx.load(std::string(kPoints) + "polyline l pointlist (p0 nowhere p1) endpolyline\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  fx.frame(&eng);
  EXPECT_TRUE(fx.has_error_containing("polyline l: unknown point or controlpoint 'nowhere'")) << fx.diags.format_all();
  EXPECT_EQ(segments(node(fx, "l")), 1u);
}

TEST(Curves, DrawnAsLinesInTheInheritedSurfaceColour) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "polyline xaxis pointlist (p0 p3) endpolyline\n"
          "polyline yaxis pointlist (p0 p1) surface G endpolyline\n"
          "group axes\n"
          "  instance xaxis surface R endinstance\n"
          "  instance yaxis surface R endinstance\n"  // the curve's own surface wins
          "endgroup\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  scene::Frame f = fx.frame(&eng);
  std::vector<scene::DrawItem> items = curve_items(f);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].node_id, "xaxis");
  EXPECT_EQ(items[0].material.color, glm::vec3(1, 0, 0));
  EXPECT_EQ(items[0].mesh, nullptr);
  EXPECT_TRUE(items[0].unlit);
  EXPECT_EQ(items[0].lines->points.size(), 2u);
  EXPECT_EQ(items[1].node_id, "yaxis");
  EXPECT_EQ(items[1].material.color, glm::vec3(0, 1, 0));
}

TEST(Curves, DrawControlsAndDrawPointsAreViewOverlays) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "bsplinecurve b controlpointlist (p0 p1 p2 p3 p4) slices 4 drawcontrols { dc } endbsplinecurve\n"
          "polyline l pointlist (p0 p1 p2) drawpoints 1 endpolyline\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  eng.vars["dc"] = "0";
  fx.frame(&eng);
  const auto& b = node(fx, "b");
  EXPECT_TRUE(b.output().overlays.empty());
  eng.vars["dc"] = "1";
  scene::Frame f = fx.frame(&eng);
  EXPECT_EQ(b.stats().topology_builds, 1u);  // a view change only
  EXPECT_EQ(b.stats().geometry_updates, 0u);
  ASSERT_EQ(b.output().overlays.size(), 1u);
  const scene::Overlay& o = b.output().overlays[0];
  EXPECT_EQ(o.kind, scene::OverlayKind::ControlMesh);
  EXPECT_EQ(o.lines.points.size() / 2, 4u);  // the control polygon
  EXPECT_EQ(o.points.points.size(), 5u);
  const auto& l = node(fx, "l");
  ASSERT_EQ(l.output().overlays.size(), 1u);
  EXPECT_EQ(l.output().overlays[0].kind, scene::OverlayKind::Sites);
  EXPECT_EQ(l.output().overlays[0].points.points.size(), 3u);
}

TEST(Curves, DefaultBSplineHasTheSpecsFourPoints) {
  SceneFixture fx;
  fx.load("bsplinecurve b endbsplinecurve\n");
  fx.frame();
  const auto& b = node(fx, "b");
  EXPECT_EQ(segments(b), 5u);  // order 4, 4 points, default slices 5
  EXPECT_EQ(fx.diags.warning_count(), 0u) << fx.diags.format_all();
}

TEST(Curves, ContainersGetNoFacetsFromCurves) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "polyline l pointlist (p0 p1 p2) endpolyline\n"
          "subdivision S instance l endinstance endsubdivision\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  fx.frame(&eng);
  EXPECT_EQ(node(fx, "S").stats().facets, 0u);
  EXPECT_EQ(node(fx, "l").output().facets.facet_start.size() <= 1, true);
}

TEST(Curves, SlicesOutsideTheirRangeAreClampedWithAWarning) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "bsplinecurve b controlpointlist (p0 p1 p2 p3) slices 5000 endbsplinecurve\n"
          "beziercurve z controlpointlist (p0 p1 p2) slices 0 endbeziercurve\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  fx.frame(&eng);
  EXPECT_EQ(segments(node(fx, "b")), 1000u);
  EXPECT_EQ(segments(node(fx, "z")), 1u);
  EXPECT_EQ(fx.located(Severity::Warning, "slices 5000 is outside 1..1000").size(), 1u) << fx.diags.format_all();
  EXPECT_EQ(fx.located(Severity::Warning, "slices 0 is outside 1..1000").size(), 1u) << fx.diags.format_all();
}

TEST(Curves, ClosedBezierReturnsToItsFirstPointAndSweepsToATorus) {
  SceneFixture fx;
  fx.load(std::string(kPoints) +
          "beziercurve z controlpointlist (p0 p1 p3 p4) closed { cl } slices 24 drawcontrols 1 endbeziercurve\n"
          "crosssection cs type circle radius 0.1 slices 6 endcrosssection\n"
          "sweep sw path z endpath crosssection cs endcrosssection endsweep\n");
  FakeEngine eng;
  eng.vars["x2"] = "2";
  eng.vars["cl"] = "1";
  fx.frame(&eng);
  EXPECT_EQ(fx.diags.error_count() + fx.diags.warning_count(), 0u) << fx.diags.format_all();
  const auto& z = node(fx, "z").output().lines.points;
  EXPECT_EQ(segments(node(fx, "z")), 24u);
  EXPECT_EQ(z.front(), glm::vec3(0, 0, 0));
  EXPECT_EQ(z.back(), glm::vec3(0, 0, 0));  // back at p0
  // The quartic of p0 p1 p3 p4 p0 at t = 1/2: (P0 + 4 P1 + 6 P3 + 4 P4 + P0) / 16.
  const glm::vec3 mid = z[2 * 12];
  EXPECT_NEAR(mid.x, (4 * 1 + 6 * 3 + 4 * 4) / 16.0, 1e-6);
  EXPECT_NEAR(mid.y, (4 * 2 + 6 * 0 + 4 * 1) / 16.0, 1e-6);
  // The control polygon closes too (4 segments: 3 edges and the closing one).
  size_t polygon = 0;
  for (const auto& o : node(fx, "z").output().overlays)
    if (o.kind == draw::OverlayKind::ControlMesh) polygon = o.lines.points.size() / 2;
  EXPECT_EQ(polygon, 4u);
  // A sweep along it is a closed tube: 24 rings, a torus.
  const auto& s = fx.scene->find_geometry("sw")->stats();
  EXPECT_EQ(s.vertices, 24u * 6u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(long(s.vertices) - long(s.edges) + long(s.facets), 0);
  // Opening it is a topology change: the cubic from p0 to p4, 25 samples, a tube with two rims.
  eng.vars["cl"] = "0";
  fx.frame(&eng);
  EXPECT_EQ(node(fx, "z").output().lines.points.back(), glm::vec3(4, 1, 0));
  EXPECT_EQ(s.vertices, 25u * 6u);
  EXPECT_EQ(s.boundary_edges, 12u);
}
