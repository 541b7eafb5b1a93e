// Per-facet surfaces through subdivision (face_origin.h, issue 18): every refined facet
// carries the surface of the control facet it descends from, at every level and for
// every scheme; Doo-Sabin's edge and vertex faces across a seam take the
// lowest-numbered facet's, sqrt(3) keeps 3 children per facet.
//
// The checks are geometric, not a re-run of the rule: on the cube and the octahedron
// (symmetric under the reflections that swap their facets) the images of the control
// edges lie in the symmetry planes, so a refined facet lies in the region of the
// control facet whose centroid direction is nearest to its own centroid, and a facet
// across a seam has its centroid on the seam (a tie). The surfaces are a permutation
// of the facet numbers, so "the lowest-numbered facet" and "the lowest surface id"
// differ and a wrong rule shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <glm/glm.hpp>

#include "algorithms/subdivision/subdivision.h"
#include "quadedge/traverse.h"
#include "shapes.h"

namespace slv {
namespace {

using algo::BoundaryInterpolation;
using algo::Scheme;

const int32_t kCubeSurfaces[6] = {13, 11, 15, 10, 14, 12};
const int32_t kOctaSurfaces[8] = {23, 21, 27, 20, 26, 22, 25, 24};

qe::Mesh with_surfaces(const qe::PolygonSoup& soup, const int32_t* surfaces) {
  qe::Mesh m = test::to_mesh(soup);
  size_t i = 0;
  qe::for_each_facet(m, [&](qe::Index f) { m.face_surface[f] = surfaces[i++]; });
  return m;
}

glm::dvec3 centroid(const qe::Mesh& m, qe::Index f) {
  glm::dvec3 c(0.0);
  int n = 0;
  for (qe::QEdge e : qe::lnext_orbit(m, m.face_edge(f))) {
    c += m.position[m.org(e)];
    ++n;
  }
  return c / double(n);
}

// Where a refined facet lies relative to the control facets' regions: the control
// facets ordered by how near their centroid direction is to the facet's (score =
// cosine), best first.
struct Place {
  std::vector<std::pair<double, qe::Index>> by_score;
  double margin() const { return by_score.size() > 1 ? by_score[0].first - by_score[1].first : 1.0; }
  // The control facets within `tol` of the best score (several on a seam).
  std::vector<qe::Index> within(double tol) const {
    std::vector<qe::Index> out;
    for (const auto& [s, f] : by_score)
      if (s >= by_score[0].first - tol) out.push_back(f);
    return out;
  }
};

Place place(const qe::Mesh& control, const glm::dvec3& c) {
  Place p;
  qe::for_each_facet(control, [&](qe::Index f) {
    p.by_score.push_back({glm::dot(glm::normalize(centroid(control, f)), glm::normalize(c)), f});
  });
  std::sort(p.by_score.begin(), p.by_score.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  return p;
}

std::map<int32_t, size_t> histogram(const qe::Mesh& m) {
  std::map<int32_t, size_t> h;
  qe::for_each_facet(m, [&](qe::Index f) { ++h[m.face_surface[f]]; });
  return h;
}

qe::Mesh refine(const qe::Mesh& control, Scheme s, int levels,
                BoundaryInterpolation b = BoundaryInterpolation::EdgeOnly) {
  algo::Subdivider sub;
  sub.rebuild(control, {s, levels, b});
  return sub.result();
}

struct PrimalCase {
  Scheme scheme;
  bool cube;  // else the octahedron
};

// The primal splits make every child inside one parent: each refined facet lies
// strictly inside its control facet's region and has its surface, and each control
// facet has the same number of children (4 per level; Catmull-Clark makes 3 of a
// triangle at the first; the cube under Loop is fan-triangulated first, 2 triangles
// per quad, and its fan diagonals break the symmetry, so there only the counts).
TEST(FaceSurfaces, PrimalChildrenTakeTheirControlFacetsSurface) {
  const PrimalCase cases[] = {{Scheme::CatmullClark, true}, {Scheme::CatmullClark, false}, {Scheme::Loop, false},
                              {Scheme::Loop, true},         {Scheme::Triangle, false},     {Scheme::Butterfly, false},
                              {Scheme::Zorin, false}};
  for (const PrimalCase& pc : cases) {
    const qe::Mesh control =
        pc.cube ? with_surfaces(test::cube(), kCubeSurfaces) : with_surfaces(test::octahedron(), kOctaSurfaces);
    for (int level = 1; level <= 3; ++level) {
      SCOPED_TRACE(std::string(algo::scheme_name(pc.scheme)) + (pc.cube ? " cube" : " octahedron") + " level " +
                   std::to_string(level));
      const qe::Mesh r = refine(control, pc.scheme, level);
      size_t checked = 0;
      const bool symmetric = !(pc.cube && pc.scheme == Scheme::Loop);
      qe::for_each_facet(r, [&](qe::Index f) {
        ++checked;
        if (!symmetric) return;
        const Place p = place(control, centroid(r, f));
        ASSERT_GT(p.margin(), 1e-9) << "a primal child on a seam";
        EXPECT_EQ(r.face_surface[f], control.face_surface[p.by_score[0].second]) << "facet " << f;
      });
      EXPECT_EQ(checked, r.facet_count());
      size_t children = size_t(1) << (2 * level);
      if (pc.cube && pc.scheme == Scheme::Loop) children *= 2;
      if (!pc.cube && pc.scheme == Scheme::CatmullClark) children = children / 4 * 3;
      const auto h = histogram(r);
      EXPECT_EQ(h.size(), control.facet_count());
      for (const auto& [s, n] : h) EXPECT_EQ(n, children) << "surface " << s;
    }
  }
}

// Doo-Sabin on the cube and sqrt(3) on the octahedron make children across control
// facets.
// Doo-Sabin, level 1: a facet inside one region has its surface, a facet across a seam
// (an edge face, a vertex face: its centroid is on the seam) the lowest-numbered
// facet's among those it straddles. Deeper levels: a facet whose centroid is clearly
// on one side of every seam has that side's surface (the faces across a seam stay
// centred on it), so no region shrinks with the level; the seams go to the
// lower-numbered facet, so facet 0 has more refined facets than the last, whose share
// grows with the level.
// sqrt(3): every facet keeps exactly 3 children per level, each across an edge of it,
// so a level-1 triangle has the surface of one of the two facets it straddles.
TEST(FaceSurfaces, ChildrenAcrossFacets) {
  for (const bool doo_sabin : {true, false}) {
    const Scheme scheme = doo_sabin ? Scheme::DooSabin : Scheme::Sqrt3;
    const qe::Mesh control =
        doo_sabin ? with_surfaces(test::cube(), kCubeSurfaces) : with_surfaces(test::octahedron(), kOctaSurfaces);
    const qe::Index last = qe::Index(control.facet_count() - 1);
    double last_share = 0.0;
    for (int level = 1; level <= 3; ++level) {
      SCOPED_TRACE(std::string(algo::scheme_name(scheme)) + " level " + std::to_string(level));
      const qe::Mesh r = refine(control, scheme, level);
      size_t across = 0;
      qe::for_each_facet(r, [&](qe::Index f) {
        const Place p = place(control, centroid(r, f));
        const int32_t s = r.face_surface[f];
        if (level == 1) {
          const std::vector<qe::Index> seam = p.within(1e-9);
          across += seam.size() > 1;
          if (doo_sabin) {
            EXPECT_EQ(s, control.face_surface[*std::min_element(seam.begin(), seam.end())]) << "facet " << f;
          } else {
            bool one = false;
            for (qe::Index g : seam) one |= control.face_surface[g] == s;
            EXPECT_TRUE(one && seam.size() == 2) << "facet " << f;
          }
          return;
        }
        if (doo_sabin && p.margin() > 0.1) EXPECT_EQ(s, control.face_surface[p.by_score[0].second]) << "facet " << f;
        bool near = false;
        for (qe::Index g : p.within(doo_sabin ? 0.6 : 0.7)) near |= control.face_surface[g] == s;
        EXPECT_TRUE(near) << "facet " << f << " has surface " << s << ", of no control facet near it";
      });
      if (level == 1) {
        // Doo-Sabin: 12 edge faces and 8 vertex faces; sqrt(3): 2 triangles per edge.
        EXPECT_EQ(across, doo_sabin ? 20u : 24u);
      }
      const auto h = histogram(r);
      EXPECT_EQ(h.size(), control.facet_count());
      EXPECT_EQ(h.count(-1), 0u);
      if (doo_sabin) {
        EXPECT_GT(h.at(control.face_surface[0]), h.at(control.face_surface[last]));
        // By count, the last facet's share grows toward its sixth as the seam faces
        // become a smaller part (1/26, 9/98, then above 0.12): a rule that gave the
        // seams more of the region at each level would shrink it.
        const double share = double(h.at(control.face_surface[last])) / double(r.facet_count());
        EXPECT_GT(share, last_share);
        if (level == 3) EXPECT_GT(share, 0.12);
        last_share = share;
      } else {
        size_t three = 1;
        for (int l = 0; l < level; ++l) three *= 3;
        for (const auto& [surface, n] : h) EXPECT_EQ(n, three) << "surface " << surface;
      }
    }
  }
}

// A corner goes to the lowest-numbered facet around it, but the seams leaving it do
// not: facet 0 of the cube has surface A, the other five B. The Doo-Sabin faces that
// take A stay near facet 0 (its face, its seams, its four corners) at every level; A
// must not creep up the seams between the B facets, one face further at each level.
TEST(FaceSurfaces, DooSabinCornersDoNotCreepAlongSeams) {
  qe::Mesh control = test::to_mesh(test::cube());
  qe::for_each_facet(control, [&](qe::Index f) { control.face_surface[f] = f == 0 ? 1 : 2; });
  const glm::dvec3 n0 = glm::normalize(centroid(control, 0));
  for (int level = 1; level <= 4; ++level) {
    const qe::Mesh r = refine(control, Scheme::DooSabin, level);
    size_t a = 0;
    qe::for_each_facet(r, [&](qe::Index f) {
      if (r.face_surface[f] != 1) return;
      ++a;
      // The cube's corners are at cosine 1/sqrt(3) = 0.577 from facet 0's direction.
      EXPECT_GT(glm::dot(glm::normalize(centroid(r, f)), n0), 0.55) << "level " << level << " facet " << f;
    });
    EXPECT_GT(a, 0u);
  }
}

// Doo-Sabin level 1 on the cube, counted: facet f gets its face face, the edge faces
// of its edges to higher-numbered facets and the vertex faces of the corners where it
// is the lowest-numbered facet.
TEST(FaceSurfaces, DooSabinLevelOneCounts) {
  const qe::Mesh control = with_surfaces(test::cube(), kCubeSurfaces);
  std::map<int32_t, size_t> expected;
  qe::for_each_facet(control, [&](qe::Index f) { ++expected[control.face_surface[f]]; });
  qe::for_each_live_edge(control, [&](qe::Index e) {
    const qe::QEdge q = qe::primal(e);
    ++expected[control.face_surface[std::min(control.left(q), control.right(q))]];
  });
  for (qe::Index v = 0; v < control.vertex_count(); ++v) {
    qe::Index lowest = qe::kNone;
    for (qe::QEdge e : qe::onext_orbit(control, control.vertex_edge(v))) lowest = std::min(lowest, control.left(e));
    ++expected[control.face_surface[lowest]];
  }
  EXPECT_EQ(histogram(refine(control, Scheme::DooSabin, 1)), expected);
}

// A facet that inherits (-1) has children that inherit: they take the container's
// surface where they are drawn, the others keep their own.
TEST(FaceSurfaces, InheritingFacetsStayInheriting) {
  qe::Mesh control = test::to_mesh(test::cube());
  control.face_surface[2] = 7;
  for (Scheme s : {Scheme::CatmullClark, Scheme::Loop, Scheme::DooSabin}) {
    const auto h = histogram(refine(control, s, 2));
    ASSERT_EQ(h.size(), 2u) << algo::scheme_name(s);
    if (s == Scheme::CatmullClark) {
      EXPECT_EQ(h.at(7), 16u);
      EXPECT_EQ(h.at(-1), 80u);
    }
    if (s == Scheme::Loop) EXPECT_EQ(h.at(7), 32u);
  }
  const auto plain = histogram(refine(test::to_mesh(test::cube()), Scheme::CatmullClark, 2));
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain.at(-1), 96u);
}

// Surfaces changed on the same control topology (the rebuild keeps its edge pairing),
// and position updates, which do not touch the facets.
TEST(FaceSurfaces, FollowRebuildsAndPositionUpdates) {
  qe::Mesh control = with_surfaces(test::cube(), kCubeSurfaces);
  algo::Subdivider sub;
  sub.rebuild(control, {Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly});
  qe::for_each_facet(control, [&](qe::Index f) { control.face_surface[f] = int32_t(30 + f); });
  sub.rebuild(control, {Scheme::CatmullClark, 2, BoundaryInterpolation::EdgeOnly});
  EXPECT_TRUE(sub.stats().control_topology_kept);
  auto h = histogram(sub.result());
  ASSERT_EQ(h.size(), 6u);
  for (qe::Index f = 0; f < 6; ++f) EXPECT_EQ(h[int32_t(30 + f)], 16u);
  for (glm::dvec3& p : control.position) p *= 2.0;
  sub.update_positions(control.position);
  EXPECT_EQ(histogram(sub.result()), h);
}

// Interpolation NONE drops the facets at the boundary (the refined level has holes and
// goes through the kernel's builder): the kept children keep their surfaces. On a
// planar-in-x,y grid Catmull-Clark reproduces x and y, so a child's centroid lies in
// its control square.
TEST(FaceSurfaces, KeptThroughTheBuilderFallback) {
  const int n = 4;
  qe::Mesh control = test::to_mesh(test::open_grid(n));
  qe::for_each_facet(control, [&](qe::Index f) { control.face_surface[f] = int32_t(100 + f); });
  for (int level = 1; level <= 2; ++level) {
    const qe::Mesh r = refine(control, Scheme::CatmullClark, level, BoundaryInterpolation::None);
    ASSERT_GT(r.facet_count(), 0u);
    qe::for_each_facet(r, [&](qe::Index f) {
      const glm::dvec3 c = centroid(r, f);
      const int i = int(std::floor(c.x)), j = int(std::floor(c.y));
      EXPECT_EQ(r.face_surface[f], 100 + j * n + i) << "level " << level << " facet " << f;
    });
    const auto h = histogram(r);
    EXPECT_EQ(h.size(), 4u);  // the (n - 2)^2 facets that do not touch the boundary
  }
}

}  // namespace
}  // namespace slv
