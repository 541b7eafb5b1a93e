// Surfaces through a container (issue 18; spec 11.5: the innermost explicit surface
// wins, SLF_INHERIT defers upward): a merged facet takes its face's own surface, else
// its object's, else that of the nearest instance above it that names one (through
// nested groups); a facet with none inherits the container's where it is drawn. The
// subdivision's refined facets keep their control facet's surface at every level, so
// changing the level does not change the colours.
#include <gtest/gtest.h>

#include <map>

#include "fake_engine.h"
#include "quadedge/traverse.h"
#include "scene_fixture.h"

using namespace slv;
using slv::test::FakeEngine;
using slv::test::SceneFixture;

namespace {

// A cube of six squares, each side given its surface another way. The container
// itself is instanced with sOuter, which only the two plain sides show.
const char* kScene = R"(
surface sInst color (1 0 0) endsurface
surface sGroupInst color (0 1 0) endsurface
surface sObj color (0 0 1) endsurface
surface sFace color (1 1 0) endsurface
surface sOuter color (1 0 1) endsurface
surface sDyn color (0 1 1) endsurface
point a (-0.5 -0.5 0.5) endpoint point b (0.5 -0.5 0.5) endpoint
point c (0.5 0.5 0.5) endpoint point d (-0.5 0.5 0.5) endpoint
face sq (a b c d) endface
face sqOwn (a b c d) surface sFace endface
object oSquare (sq) endobject
object oOwn (sq) surface sObj endobject
object oFace (sqOwn) endobject
group gBottom instance oSquare rotate (1 0 0) (180) endinstance endgroup
group gOuter instance gBottom endinstance endgroup
subdivision C
  subdivisions { n }
  instance oSquare id top surface sInst endinstance
  instance gOuter surface sGroupInst endinstance
  instance oOwn id front surface sInst rotate (1 0 0) (90) endinstance
  instance oFace id back surface sInst rotate (1 0 0) (-90) endinstance
  instance oSquare id right surface { s } rotate (0 1 0) (90) endinstance
  instance oSquare id left rotate (0 1 0) (-90) endinstance
endsubdivision
group world instance C surface sOuter endinstance endgroup
)";

std::map<std::string, size_t> surfaces_of(SceneFixture& fx) {
  const qe::Mesh* m = fx.scene->find_geometry("C")->mesh();
  std::map<int, std::string> name;
  for (const char* s : {"sInst", "sGroupInst", "sObj", "sFace", "sOuter", "sDyn"}) name[fx.scene->surface_index(s)] = s;
  name[-1] = "inherit";
  std::map<std::string, size_t> h;
  qe::for_each_facet(*m, [&](qe::Index f) { ++h[name.at(m->face_surface[f])]; });
  return h;
}

TEST(ContainerSurfaces, InnermostExplicitSurfaceAtEveryLevel) {
  SceneFixture fx;
  fx.load(kScene);
  FakeEngine eng;
  eng.vars = {{"n", "0"}, {"s", ""}};
  for (int level : {0, 1, 2, 3, 1, 0}) {
    eng.vars["n"] = std::to_string(level);
    fx.frame(&eng);
    const size_t per_side = size_t(1) << (2 * level);
    const std::map<std::string, size_t> want = {{"sInst", per_side},   {"sGroupInst", per_side},
                                                {"sObj", per_side},    {"sFace", per_side},
                                                {"inherit", 2 * per_side}};
    EXPECT_EQ(surfaces_of(fx), want) << "level " << level << "\n" << fx.diags.format_all();
  }
  EXPECT_EQ(fx.scene->find_geometry("C")->stats().boundary_edges, 0u);
}

// A dynamic instance surface is part of what the control mesh is merged from.
TEST(ContainerSurfaces, ADynamicInstanceSurfaceReachesTheRefinedFacets) {
  SceneFixture fx;
  fx.load(kScene);
  FakeEngine eng;
  eng.vars = {{"n", "2"}, {"s", ""}};
  fx.frame(&eng);
  EXPECT_EQ(surfaces_of(fx).at("inherit"), 32u);
  eng.vars["s"] = "sDyn";
  fx.frame(&eng);
  const auto h = surfaces_of(fx);
  EXPECT_EQ(h.at("inherit"), 16u);
  EXPECT_EQ(h.at("sDyn"), 16u);
}

}  // namespace
