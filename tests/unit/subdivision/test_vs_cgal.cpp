// Doo-Sabin, smooth Loop, Catmull-Clark and sqrt(3) against CGAL's
// Subdivision_method_3 on closed meshes: the vertex sets agree (nearest neighbour, one
// to one) within 1e-9 of the bounding-box diagonal. The only CGAL translation unit of
// the subdivision tests.
#include <gtest/gtest.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include "algorithms/subdivision/subdivision.h"
#include "shapes.h"

namespace slv {
namespace {

using K = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
using algo::Scheme;

SurfaceMesh to_cgal(const qe::PolygonSoup& soup) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (const auto& p : soup.positions) v.push_back(m.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (size_t f = 0; f < soup.facet_count(); ++f) {
    std::vector<SurfaceMesh::Vertex_index> loop;
    for (uint32_t k = soup.facet_start[f]; k < soup.facet_start[f + 1]; ++k) loop.push_back(v[soup.facet_vertices[k]]);
    EXPECT_NE(m.add_face(loop), SurfaceMesh::null_face());
  }
  return m;
}

std::vector<glm::dvec3> cgal_refine(const qe::PolygonSoup& soup, Scheme s, int levels) {
  SurfaceMesh m = to_cgal(soup);
  namespace SM = CGAL::Subdivision_method_3;
  const auto np = CGAL::parameters::number_of_iterations(levels);
  switch (s) {
    case Scheme::CatmullClark: SM::CatmullClark_subdivision(m, np); break;
    case Scheme::Loop: SM::Loop_subdivision(m, np); break;
    case Scheme::DooSabin: SM::DooSabin_subdivision(m, np); break;
    case Scheme::Sqrt3: SM::Sqrt3_subdivision(m, np); break;
    default: ADD_FAILURE() << "no CGAL oracle";
  }
  std::vector<glm::dvec3> out;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    out.push_back({p.x(), p.y(), p.z()});
  }
  return out;
}

void expect_matches_cgal(const std::string& name, const qe::PolygonSoup& soup, Scheme s, int levels) {
  SCOPED_TRACE(name + " " + algo::scheme_name(s) + " x" + std::to_string(levels));
  algo::Subdivider d;
  d.rebuild(test::to_mesh(soup), {s, levels, algo::BoundaryInterpolation::EdgeOnly});
  const auto oracle = cgal_refine(soup, s, levels);
  const double diag = test::bbox_diagonal(oracle);
  std::string why;
  const double dist = test::max_matched_distance(d.result().position, oracle, 1e-3 * diag, &why);
  ASSERT_GE(dist, 0.0) << why;
  EXPECT_LE(dist, 1e-9 * diag);
}

TEST(SubdivisionVsCgal, CatmullClarkClosed) {
  for (int l = 1; l <= 3; ++l) {
    expect_matches_cgal("cube", test::cube(), Scheme::CatmullClark, l);
    expect_matches_cgal("pentagon_prism", test::prism(5), Scheme::CatmullClark, l);
    expect_matches_cgal("octahedron", test::octahedron(), Scheme::CatmullClark, l);
    expect_matches_cgal("genus2", test::genus2(), Scheme::CatmullClark, l);
  }
}

TEST(SubdivisionVsCgal, LoopClosed) {
  for (int l = 1; l <= 3; ++l) {
    expect_matches_cgal("octahedron", test::octahedron(), Scheme::Loop, l);
    expect_matches_cgal("tri_cube", test::triangulated(test::cube()), Scheme::Loop, l);
    expect_matches_cgal("tri_torus", test::triangulated(test::torus(6, 5)), Scheme::Loop, l);
  }
}

TEST(SubdivisionVsCgal, DooSabinClosed) {
  for (int l = 1; l <= 3; ++l) {
    expect_matches_cgal("cube", test::cube(), Scheme::DooSabin, l);
    expect_matches_cgal("octahedron", test::octahedron(), Scheme::DooSabin, l);
    expect_matches_cgal("pentagon_prism", test::prism(5), Scheme::DooSabin, l);
    expect_matches_cgal("torus", test::torus(6, 5), Scheme::DooSabin, l);
    expect_matches_cgal("genus2", test::genus2(), Scheme::DooSabin, l);
  }
}

TEST(SubdivisionVsCgal, Sqrt3Closed) {
  for (int l = 1; l <= 3; ++l) {
    expect_matches_cgal("octahedron", test::octahedron(), Scheme::Sqrt3, l);
    expect_matches_cgal("tri_cube", test::triangulated(test::cube()), Scheme::Sqrt3, l);
    expect_matches_cgal("tri_torus", test::triangulated(test::torus(6, 5)), Scheme::Sqrt3, l);
  }
}

}  // namespace
}  // namespace slv
