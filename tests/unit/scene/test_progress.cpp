// Long evaluations report progress and can be cancelled (util/progress.h): the node
// keeps its previous output, says so once, is not re-run every frame, and is rebuilt
// whole at the next change of an input.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>

#include "fake_engine.h"
#include "scene/stats.h"
#include "scene_fixture.h"
#include "util/parallel.h"
#include "util/progress.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {

// A terrain over n scattered points whose type is the variable `type`.
std::string terrain_scene(int n) {
  std::string s, names;
  for (int i = 0; i < n; ++i) {
    // A deterministic scatter (golden-ratio sequence), no duplicates.
    const double x = std::fmod(i * 0.6180339887498949, 1.0), y = std::fmod(i * 0.7548776662466927, 1.0);
    const std::string id = "p" + std::to_string(i);
    s += "point " + id + " (" + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(x * y) + ") endpoint\n";
    names += id + " ";
  }
  return s + "terrain t (" + names + ") type { type } endterrain\n";
}

struct Recorder : progress::Listener {
  std::vector<progress::Report> reports;
  size_t cancel_after = SIZE_MAX;  // reports before saying stop
  bool on_progress(const progress::Report& r) override {
    reports.push_back(r);
    return reports.size() < cancel_after;
  }
};

// Every clock check reports (the tests do not wait a quarter second).
struct EagerTiming {
  progress::Timing saved = progress::timing();
  EagerTiming() { progress::timing() = {0.0, 0.0}; }
  ~EagerTiming() { progress::timing() = saved; }
};

void refresh_watched(SceneFixture& fx, FakeEngine& eng, progress::Listener* l) {
  fx.scene->evaluate(eng);
  progress::Watch w(l);
  fx.scene->refresh();
}

size_t count_containing(const Diagnostics& d, const std::string& part) {
  size_t n = 0;
  for (const Diagnostic& x : d.all()) n += x.message.find(part) != std::string::npos;
  return n;
}

}  // namespace

TEST(Progress, ReportsNameTheNodeAndStageAndGrow) {
  EagerTiming eager;
  SceneFixture fx;
  fx.load(terrain_scene(3000));
  FakeEngine eng;
  eng.vars["type"] = "1";  // exhaustive location: long enough to report many times
  Recorder rec;
  refresh_watched(fx, eng, &rec);
  EXPECT_FALSE(fx.scene->refresh_cancelled());
  ASSERT_GT(rec.reports.size(), 3u);
  double last = -1;
  for (const progress::Report& r : rec.reports) {
    EXPECT_EQ(r.subject, "terrain t");
    EXPECT_NE(r.stage.find("Delaunay"), std::string::npos) << r.stage;
    if (r.stage.find("inserting points") == std::string::npos) continue;
    EXPECT_GE(r.fraction, last);
    EXPECT_LE(r.fraction, 1.0);
    last = r.fraction;
  }
  EXPECT_GT(last, 0.5);
  const scene::GeometryNode* t = fx.scene->find_geometry("t");
  EXPECT_EQ(t->stats().facets, size_t(2 * 3000 - 2) - t->stats().boundary_edges);  // 2n - 2 - h
}

TEST(Progress, CancelKeepsThePreviousResultUntilAnInputChanges) {
  EagerTiming eager;
  SceneFixture fx;
  fx.load(terrain_scene(3000));
  FakeEngine eng;
  eng.vars["type"] = "3";
  fx.frame(&eng);  // unwatched: divide and conquer
  scene::GeometryNode* t = fx.scene->find_geometry("t");
  const uint64_t version = t->output().topology_version;
  const size_t facets = t->stats().facets, builds = t->stats().topology_builds;
  ASSERT_GT(facets, 5000u);

  eng.vars["type"] = "1";
  Recorder stop;
  stop.cancel_after = 3;
  refresh_watched(fx, eng, &stop);
  EXPECT_TRUE(fx.scene->refresh_cancelled());
  EXPECT_TRUE(t->cancelled());
  EXPECT_EQ(stop.reports.size(), 3u);
  EXPECT_EQ(t->output().topology_version, version);  // the previous triangulation is drawn
  EXPECT_EQ(t->stats().facets, facets);
  EXPECT_EQ(t->stats().topology_builds, builds);
  EXPECT_EQ(count_containing(fx.diags, "terrain t: evaluation cancelled in Delaunay"), 1u);
  std::string err;
  EXPECT_FALSE(scene::export_node(*fx.scene, "t", "/tmp/slv_cancelled.obj", &err));
  EXPECT_NE(err.find("cancelled"), std::string::npos) << err;

  // Unchanged inputs: not evaluated (or cancelled) again.
  Recorder quiet;
  refresh_watched(fx, eng, &quiet);
  EXPECT_FALSE(fx.scene->refresh_cancelled());
  EXPECT_TRUE(quiet.reports.empty());
  EXPECT_EQ(t->stats().topology_builds, builds);
  EXPECT_EQ(count_containing(fx.diags, "evaluation cancelled"), 1u);

  // An input changes: rebuilt whole, the same triangulation size as before.
  eng.vars["type"] = "0";
  fx.frame(&eng);
  EXPECT_FALSE(t->cancelled());
  EXPECT_EQ(t->stats().topology_builds, builds + 1);
  EXPECT_EQ(t->stats().facets, facets);
  EXPECT_NE(t->output().topology_version, version);
}

TEST(Progress, UnwatchedWorkNeverReportsAndOtherThreadsStaySilent) {
  EagerTiming eager;
  Recorder rec;
  progress::Watch w(&rec);
  std::thread other([] {
    EXPECT_FALSE(progress::watched());
    progress::Stage s("elsewhere", 1000000);
    for (size_t i = 0; i < 1000000; ++i) s.advance(i);
  });
  other.join();
  EXPECT_TRUE(rec.reports.empty());
  {
    progress::Stage s("here", 100000);
    for (size_t i = 0; i < 100000; ++i) s.advance(i);
  }
  ASSERT_FALSE(rec.reports.empty());
  EXPECT_EQ(rec.reports.back().stage, "here");
}

TEST(Progress, CancelThroughATwoThreadLoopJoinsTheOtherThread) {
  // A std::thread destroyed while joinable ends the process: the loop must join it as
  // the exception passes (util::joined_on_unwind).
  util::second_thread_allowed() = true;
  bool other_ran = false;
  EXPECT_THROW(util::parallel_halves(1000, 0,
                                     [&](size_t lo, size_t) {
                                       if (lo == 0) throw progress::Cancelled();
                                       other_ran = true;
                                     }),
               progress::Cancelled);
  EXPECT_TRUE(other_ran);
}
