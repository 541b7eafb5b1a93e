// Test shapes named by feature (in the spirit of OpenSubdiv's regression shapes), as
// polygon soups with sharpness tags, plus the soup -> qe::Mesh step and a
// nearest-neighbour comparison of vertex sets.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/builder.h"
#include "quadedge/mesh.h"

namespace slv::test {

struct Shape {
  std::string name;
  qe::PolygonSoup soup;
};

qe::Mesh to_mesh(const qe::PolygonSoup& soup);

qe::PolygonSoup cube();
qe::PolygonSoup octahedron();
qe::PolygonSoup seed_tetrahedron();  // the seed's mTetra: e2 sharpness 2, e3 infinite, v1 corner
qe::PolygonSoup open_grid(int n);     // n x n quads in the plane z = 0, a boundary
qe::PolygonSoup fan_disk(int valence);  // one interior vertex of the given valence, quads
qe::PolygonSoup prism(int sides);     // two n-gons and n quads
qe::PolygonSoup torus(int nu, int nv, double R = 2.0, double r = 0.7);
qe::PolygonSoup genus2();             // a slab with two square holes, quads
qe::PolygonSoup triangulated(const qe::PolygonSoup& soup);  // fan split, keeps tags
qe::PolygonSoup regular_triangle_grid(int n);  // planar, interior valence 6

// Quad shapes for Catmull-Clark (sharpness variants included).
std::vector<Shape> catmark_shapes();
// Triangle shapes for Loop.
std::vector<Shape> loop_shapes();

double bbox_diagonal(const std::vector<glm::dvec3>& p);

// Matches every point of `a` with its nearest point of `b` (each b used once). Returns
// the largest distance, or a negative value when the sizes differ or a b point would
// be used twice (within the grid search radius `radius`). `match`, if given, receives
// for every point of `a` the index of its partner in `b`.
double max_matched_distance(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b, double radius,
                            std::string* why = nullptr, std::vector<uint32_t>* match = nullptr);

}  // namespace slv::test
