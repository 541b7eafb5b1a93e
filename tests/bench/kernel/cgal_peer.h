// The CGAL side of the kernel benchmark, behind a CGAL-free header (CGAL's headers
// are slow to compile, so they live in cgal_peer.cpp only).
#pragma once

#include <cstddef>

#include "quadedge/builder.h"

namespace slv::bench {

struct CgalBuild {
  size_t vertices = 0, edges = 0, faces = 0;
  size_t heap_bytes = 0;  // heap in use by the finished Surface_mesh
  bool valid = false;     // CGAL::is_valid_polygon_mesh
};

// Surface_mesh<Epick::Point_3> via Polygon_mesh_processing::polygon_soup_to_polygon_mesh.
// Points and polygons are converted to CGAL containers before the clock starts.
class CgalPeer {
 public:
  explicit CgalPeer(const qe::PolygonSoup& soup);
  ~CgalPeer();
  CgalBuild build_soup_to_mesh();  // timed by the caller
  CgalBuild build_add_face_loop();  // add_vertex/add_face one by one
  // soup_to_mesh plus the attributes a qe::Mesh always carries (edge sharpness,
  // vertex corner flag and sharpness, face surface id) as property maps: same content.
  CgalBuild build_with_attributes();
 private:
  struct Impl;
  Impl* impl_;
};

size_t heap_in_use();  // glibc mallinfo2: bytes allocated and not freed

}  // namespace slv::bench
