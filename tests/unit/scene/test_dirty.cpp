#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fake_engine.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {
const char* kMovingQuad = R"(
mesh m
  vertex a (0 0 0) endvertex  vertex b (1 0 0) endvertex
  vertex c ({ cx } 1 0) endvertex  vertex d (0 1 0) endvertex
  facet q (a b c d) endfacet
endmesh
)";
}

TEST(DirtyTracking, PositionOnlyChangesDoNotRebuildTopology) {
  SceneFixture fx;
  fx.load(kMovingQuad);
  FakeEngine eng;
  eng.vars["cx"] = "1";
  fx.frame(&eng);
  scene::GeometryNode* m = fx.scene->find_geometry("m");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->stats().topology_builds, 1u);
  uint64_t gv = m->output().geometry_version, tv = m->output().topology_version;

  // A frame in which nothing changed does no geometry work.
  fx.frame(&eng);
  EXPECT_EQ(m->output().geometry_version, gv);
  EXPECT_EQ(m->stats().geometry_updates, 0u);

  eng.vars["cx"] = "2.5";
  fx.frame(&eng);
  EXPECT_EQ(m->stats().topology_builds, 1u);
  EXPECT_EQ(m->stats().geometry_updates, 1u);
  EXPECT_EQ(m->output().topology_version, tv);
  EXPECT_GT(m->output().geometry_version, gv);
  EXPECT_DOUBLE_EQ(m->mesh()->position[2].x, 2.5);
  EXPECT_FLOAT_EQ(m->output().buffers.positions[2].x, 2.5f);
  EXPECT_FLOAT_EQ(m->stats().bbox_max.x, 2.5);
}

TEST(DirtyTracking, FailingDynamicValueKeepsLastGoodValueAndReportsOnce) {
  SceneFixture fx;
  fx.load(kMovingQuad);
  FakeEngine eng;
  eng.vars["cx"] = "3";
  fx.frame(&eng);
  eng.vars.erase("cx");  // the script now fails
  for (int i = 0; i < 5; ++i) fx.frame(&eng);
  size_t reports = 0;
  for (const Diagnostic& d : fx.diags.all())
    if (d.message.find("Tcl error in dynamic value { cx }") != std::string::npos) ++reports;
  EXPECT_EQ(reports, 1u);
  EXPECT_DOUBLE_EQ(fx.scene->find_geometry("m")->mesh()->position[2].x, 3.0);
  // The diagnostic carries the value's location in the file.
  for (const Diagnostic& d : fx.diags.all())
    if (d.message.find("dynamic value") != std::string::npos) {
      EXPECT_EQ(d.loc.line, 4);
      EXPECT_GT(d.loc.col, 0);
    }
  // Recovering and failing again reports again (once).
  eng.vars["cx"] = "4";
  fx.frame(&eng);
  eng.vars.erase("cx");
  fx.frame(&eng);
  fx.frame(&eng);
  reports = 0;
  for (const Diagnostic& d : fx.diags.all())
    if (d.message.find("Tcl error in dynamic value") != std::string::npos) ++reports;
  EXPECT_EQ(reports, 2u);
}

// A script that yields Tcl's "Inf" or "NaN" (or an out-of-range decimal) is no error to
// Tcl, but as a coordinate it would make an infinite bounding box and NaN normals: it is
// reported once as an error of the value, and the last good value is kept.
TEST(DirtyTracking, NonFiniteDynamicValueIsAnErrorAndKeepsLastGoodValue) {
  for (const char* bad : {"Inf", "-Inf", "NaN", "1e400", " inf "}) {
    SceneFixture fx;
    fx.load(kMovingQuad);
    FakeEngine eng;
    eng.vars["cx"] = "3";
    fx.frame(&eng);
    eng.vars["cx"] = bad;
    for (int i = 0; i < 4; ++i) fx.frame(&eng);
    size_t reports = 0;
    for (const Diagnostic& d : fx.diags.all())
      if (d.severity == Severity::Error &&
          d.message.find("dynamic value { cx } gave '" + std::string(bad) +
                         "', not a finite number (keeping the last good value)") != std::string::npos) {
        ++reports;
        EXPECT_EQ(d.loc.line, 4);
      }
    EXPECT_EQ(reports, 1u) << bad << "\n" << fx.diags.format_all();
    scene::GeometryNode* m = fx.scene->find_geometry("m");
    EXPECT_DOUBLE_EQ(m->mesh()->position[2].x, 3.0) << bad;
    EXPECT_FLOAT_EQ(m->stats().bbox_max.x, 3.0f) << bad;
    // A good value again is taken (and a later bad one reported again).
    eng.vars["cx"] = "2";
    fx.frame(&eng);
    EXPECT_DOUBLE_EQ(m->mesh()->position[2].x, 2.0) << bad;
  }
}

// Coordinates beyond +-1e18 (finite, but squared lengths overflow the renderer's floats
// and areas overflow doubles): a literal is reported and clamped, a dynamic value is an
// error that keeps the last good value; nothing non-finite reaches the geometry.
TEST(DirtyTracking, CoordinatesBeyondTheDrawableRangeAreErrors) {
  SceneFixture fx;
  fx.load(std::string(kMovingQuad) + "point far (-1e200 0 1e18) endpoint\n");
  FakeEngine eng;
  eng.vars["cx"] = "2";
  fx.frame(&eng);
  eng.vars["cx"] = "1.5e217";  // exp(500)
  for (int i = 0; i < 3; ++i) fx.frame(&eng);
  const std::vector<std::string> errors = fx.located(Severity::Error, "");
  ASSERT_EQ(errors.size(), 2u) << fx.diags.format_all();
  EXPECT_EQ(errors[0], "7:12 point far: coordinate -1e200 is beyond +-1e18, the range slideview draws; using -1e18");
  EXPECT_EQ(errors[1], "4:13 dynamic value { cx } gave 1.5e217, beyond +-1e18, the range slideview draws "
                       "(keeping the last good value)");
  const auto* far = fx.scene->find_point("far");
  ASSERT_NE(far, nullptr);
  EXPECT_EQ(far->position(), glm::dvec3(-1e18, 0, 1e18));  // 1e18 itself is in range
  scene::GeometryNode* m = fx.scene->find_geometry("m");
  EXPECT_DOUBLE_EQ(m->mesh()->position[2].x, 2.0);
  EXPECT_TRUE(std::isfinite(m->stats().bbox_max.x));
}

// A bare word where a number or flag goes has no value unless it is an SLF_ constant:
// it is reported at the word (it used to read as 0 silently).
TEST(DirtyTracking, UnknownWordWhereANumberGoesIsReportedAtTheWord) {
  SceneFixture fx;
  fx.load(R"(point a (0 foo 0) endpoint
point b (SLF_PI 0 $SLF_INFINITY) endpoint
mesh m
  vertex v (1 NaN 0) endvertex
endmesh
subdivision s type SLF_LOOP subdivisions lots shading SLF_PHONG instance m endinstance endsubdivision
light l type SLF_AMBIENT endlight
)");
  const std::vector<std::string> words = fx.located(Severity::Error, "which is no SLF_ constant");
  ASSERT_EQ(words.size(), 3u) << fx.diags.format_all();
  EXPECT_EQ(words[0], "1:12 point a: argument 1: expected a number but found the word 'foo', "
                      "which is no SLF_ constant (read as 0)");
  EXPECT_NE(words[1].find("4:15 mesh m, vertex v: argument 1: expected a number but found the word 'NaN'"),
            std::string::npos) << words[1];
  EXPECT_NE(words[2].find("subdivision s: field 'subdivisions': expected a number but found the word 'lots'"),
            std::string::npos) << words[2];
}

// A flag field's literal must be one of its family's values; anything else is warned
// about at the value (the nodes would silently read it as some other value). Valid
// values, SLF_ names and the families' edges pass.
TEST(DirtyTracking, FlagValuesOutsideTheirFamilyAreWarnedAtTheValue) {
  SceneFixture fx;
  fx.load(R"(point a (0 0 0) endpoint point b (1 0 0) endpoint point c (0 1 0) endpoint
face f (a b c) endface
object o (f) shading 99 solid SLF_HOLLOW lod 2.5 endobject
object ok (f) shading SLF_PHONG solid 1 lod 3 endobject
light l type 4 endlight
light l2 type SLF_SPOT endlight
camera c projection -1 endcamera
terrain t (a b c) accuracy SLF_EXACT endterrain
terrain t2 (a b c) accuracy 3 endterrain
)");
  const std::vector<std::string> w = fx.located(Severity::Warning, "is not one of");
  ASSERT_EQ(w.size(), 5u) << fx.diags.format_all();
  EXPECT_EQ(w[0], "3:22 object o: shading 99 is not one of SLF_INHERIT, SLF_WIRE, SLF_FLAT, SLF_GOURAUD, "
                  "SLF_PHONG (0-4)");
  EXPECT_NE(w[1].find("object o: lod 2.5 is not one of"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("light l: type 4 is not one of SLF_AMBIENT"), std::string::npos) << w[2];
  EXPECT_NE(w[3].find("camera c: projection -1 is not one of"), std::string::npos) << w[3];
  EXPECT_NE(w[4].find("terrain t2: accuracy 3 is not one of"), std::string::npos) << w[4];
}

TEST(DirtyTracking, ScriptsAreCompiledOnce) {
  SceneFixture fx;
  fx.load(kMovingQuad);
  FakeEngine eng;
  eng.vars["cx"] = "1";
  for (int i = 0; i < 10; ++i) fx.frame(&eng);
  EXPECT_EQ(eng.compiles, 1);
  EXPECT_EQ(eng.evaluations, 10);
}

TEST(DirtyTracking, ObjectFollowsItsMovingPoint) {
  SceneFixture fx;
  fx.load(R"(
point a (0 0 0) endpoint  point b ({ bx } 0 0) endpoint  point c (0 1 0) endpoint
face f (a b c) endface
object o (f) endobject
)");
  FakeEngine eng;
  eng.vars["bx"] = "1";
  fx.frame(&eng);
  scene::GeometryNode* o = fx.scene->find_geometry("o");
  eng.vars["bx"] = "7";
  fx.frame(&eng);
  EXPECT_EQ(o->stats().topology_builds, 1u);
  EXPECT_EQ(o->stats().geometry_updates, 1u);
  EXPECT_FLOAT_EQ(o->output().buffers.bbox_max.x, 7.0f);
}

// Integer reads of any number are defined: truncated toward 0, clamped to int's range
// (a plain cast of 1e300 is undefined behaviour), NaN as 0.
TEST(DirtyTracking, IntegerReadsOfHugeValuesClamp) {
  EXPECT_EQ(scene::make_number_slot(1e300).as_int(), std::numeric_limits<int>::max());
  EXPECT_EQ(scene::make_number_slot(-1e300).as_int(), std::numeric_limits<int>::min());
  EXPECT_EQ(scene::make_number_slot(2147483647.9).as_int(), std::numeric_limits<int>::max());
  EXPECT_EQ(scene::make_number_slot(-3.9).as_int(), -3);
  EXPECT_EQ(scene::make_number_slot(std::nan("")).as_int(), 0);
}
