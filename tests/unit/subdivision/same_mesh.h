// Two meshes with the same records: every quarter-edge's origin and Onext, the faces'
// hole flags and the sharpness attributes (the direct child writer against the level
// path, two threads against one).
#pragma once

#include <gtest/gtest.h>

#include "quadedge/mesh.h"

namespace slv::test {

inline void expect_same_mesh(const qe::Mesh& a, const qe::Mesh& b) {
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  ASSERT_EQ(a.edge_capacity(), b.edge_capacity());
  ASSERT_EQ(a.face_count(), b.face_count());
  for (qe::QEdge q = 0; q < 4 * a.edge_capacity(); ++q) {
    ASSERT_EQ(a.org(q), b.org(q)) << q;
    ASSERT_EQ(a.onext(q), b.onext(q)) << q;
  }
  EXPECT_EQ(a.face_hole, b.face_hole);
  EXPECT_EQ(a.edge_sharpness, b.edge_sharpness);
  EXPECT_EQ(a.vertex_sharpness, b.vertex_sharpness);
  EXPECT_EQ(a.vertex_corner, b.vertex_corner);
}

}  // namespace slv::test
