#include "cgal_peer.h"

#include <malloc.h>

#include <array>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

namespace slv::bench {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

size_t heap_in_use() {
  const struct mallinfo2 mi = mallinfo2();
  return mi.uordblks + mi.hblkhd;
}

struct CgalPeer::Impl {
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
};

CgalPeer::CgalPeer(const qe::PolygonSoup& s) : impl_(new Impl) {
  impl_->points.reserve(s.positions.size());
  for (const auto& p : s.positions) impl_->points.emplace_back(p.x, p.y, p.z);
  impl_->polygons.resize(s.facet_count());
  for (size_t f = 0; f < s.facet_count(); ++f)
    impl_->polygons[f].assign(s.facet_vertices.begin() + s.facet_start[f], s.facet_vertices.begin() + s.facet_start[f + 1]);
}

CgalPeer::~CgalPeer() { delete impl_; }

namespace {
CgalBuild describe(const Mesh& m, size_t heap_before) {
  CgalBuild b;
  b.vertices = m.number_of_vertices();
  b.edges = m.number_of_edges();
  b.faces = m.number_of_faces();
  b.heap_bytes = heap_in_use() - heap_before;
  b.valid = CGAL::is_valid_polygon_mesh(m);
  return b;
}
}  // namespace

CgalBuild CgalPeer::build_soup_to_mesh() {
  const size_t before = heap_in_use();
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(impl_->points, impl_->polygons, m);
  return describe(m, before);
}

CgalBuild CgalPeer::build_with_attributes() {
  const size_t before = heap_in_use();
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(impl_->points, impl_->polygons, m);
  m.add_property_map<Mesh::Edge_index, float>("e:sharpness", 0.0f);
  m.add_property_map<Mesh::Vertex_index, unsigned char>("v:corner", 0);
  m.add_property_map<Mesh::Vertex_index, float>("v:sharpness", 0.0f);
  m.add_property_map<Mesh::Face_index, int>("f:surface", -1);
  return describe(m, before);
}

CgalBuild CgalPeer::build_add_face_loop() {
  const size_t before = heap_in_use();
  Mesh m;
  m.reserve(impl_->points.size(), impl_->points.size() + impl_->polygons.size(), impl_->polygons.size());
  std::vector<Mesh::Vertex_index> vs;
  vs.reserve(impl_->points.size());
  for (const auto& p : impl_->points) vs.push_back(m.add_vertex(p));
  std::vector<Mesh::Vertex_index> face;
  for (const auto& poly : impl_->polygons) {
    face.clear();
    for (std::size_t i : poly) face.push_back(vs[i]);
    m.add_face(face);
  }
  return describe(m, before);
}

}  // namespace slv::bench
