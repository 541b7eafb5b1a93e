// Readers and writers: exact round trips, tags, welding, and errors (with line
// numbers) instead of crashes on damaged files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "io/mesh_io.h"
#include "quadedge/checks.h"
#include "quadedge/traverse.h"

namespace slv::io {
namespace {

qe::PolygonSoup tetra() {
  qe::PolygonSoup s;
  s.positions = {{1, -1, 1}, {-1, 1, 1}, {1, 1, -1}, {-1, -1, -1}};
  s.add_facet({1, 0, 2});
  s.add_facet({3, 2, 0});
  s.add_facet({2, 3, 1});
  s.add_facet({0, 1, 3});
  return s;
}

// Coordinates that 6- or 15-digit printing would not reproduce.
qe::PolygonSoup awkward() {
  qe::PolygonSoup s;
  s.positions = {{0.1, 1.0 / 3.0, M_PI}, {1e-300, -2.5e300, 5e-324}, {std::nextafter(1.0, 2.0), -0.0, 123456789.123456789},
                 {-1.0 / 7.0, 2.0 / 3.0, 1e-7}};
  s.add_facet({0, 1, 2});
  s.add_facet({0, 2, 3, 1});
  return s;
}

void expect_same_geometry(const qe::PolygonSoup& a, const qe::PolygonSoup& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.positions[i][k], b.positions[i][k]) << "vertex " << i;
  EXPECT_EQ(a.facet_start, b.facet_start);
  EXPECT_EQ(a.facet_vertices, b.facet_vertices);
}

TEST(Obj, RoundTripIsExact) {
  const qe::PolygonSoup s = awkward();
  qe::PolygonSoup back;
  std::string err;
  ASSERT_TRUE(read_obj(write_obj(s), back, &err)) << err;
  expect_same_geometry(s, back);
}

TEST(Obj, CreaseAndCornerTagsRoundTrip) {
  qe::PolygonSoup s = tetra();
  s.vertex_corner = {1, 0, 0, 0};
  s.vertex_sharpness = {0, 0, 1.5f, 0};
  s.edge_tags = {{0, 1, 0.0f}, {0, 2, 2.0f}, {0, 3, 1e30f}};
  qe::Mesh m;
  qe::build_mesh(s, m);
  const std::string text = write_obj(qe::mesh_to_soup(m));
  EXPECT_NE(text.find("t crease 2/1/0 0 2 2\n"), std::string::npos) << text;
  EXPECT_TRUE(text.find("t crease 2/1/0 0 3 1e+30\n") != std::string::npos ||
              text.find("t crease 2/1/0 3 0 1e+30\n") != std::string::npos) << text;
  EXPECT_EQ(text.find("t crease 2/1/0 0 1"), std::string::npos);  // smooth edges are not tagged
  EXPECT_NE(text.find("t corner 1/1/0 0 10\n"), std::string::npos);
  EXPECT_NE(text.find("t corner 1/1/0 2 1.5\n"), std::string::npos);
  qe::PolygonSoup back;
  std::string err;
  ASSERT_TRUE(read_obj(text, back, &err)) << err;
  qe::Mesh m2;
  EXPECT_TRUE(qe::build_mesh(back, m2).ok());
  EXPECT_EQ(m2.vertex_corner, (std::vector<uint8_t>{1, 0, 0, 0}));
  EXPECT_EQ(m2.vertex_sharpness[2], 1.5f);
  EXPECT_EQ(m2.edge_sharpness[qe::edge_of(qe::find_edge(m2, 0, 2))], 2.0f);
  EXPECT_EQ(m2.edge_sharpness[qe::edge_of(qe::find_edge(m2, 0, 3))], 1e30f);
  EXPECT_EQ(m2.edge_sharpness[qe::edge_of(qe::find_edge(m2, 0, 1))], 0.0f);
}

TEST(Obj, IndexFormsAndRelativeIndices) {
  const std::string text =
      "# comment\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\nv 0 1 0\no thing\ns off\n"
      "f 1/1/1 2/1/1 3//1\nf -4 -2 -1\nusemtl x\n";
  qe::PolygonSoup s;
  std::string err;
  ASSERT_TRUE(read_obj(text, s, &err)) << err;
  EXPECT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.facet_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(Obj, ErrorsNameTheLine) {
  qe::PolygonSoup s;
  std::string err;
  EXPECT_FALSE(read_obj("v 0 0 0\nv 1 0 0\nf 1 2 9\n", s, &err, "x.obj"));
  EXPECT_EQ(err, "x.obj:3: bad vertex index '9'");
  EXPECT_FALSE(read_obj("v 0 0\n", s, &err, "x.obj"));
  EXPECT_EQ(err, "x.obj:1: 'v' needs 3 numbers");
  EXPECT_FALSE(read_obj("v 0 0 zz\n", s, &err, "x.obj"));
  EXPECT_NE(err.find("x.obj:1: bad number"), std::string::npos);
  EXPECT_FALSE(read_obj("v 0 0 0\n\nt crease 2/1/0 0\n", s, &err, "x.obj"));
  EXPECT_NE(err.find("x.obj:3:"), std::string::npos);
  EXPECT_FALSE(read_obj("v 0 0 0\nf 1 0 1\n", s, &err, "x.obj"));  // index 0 is not OBJ
  EXPECT_FALSE(read_obj("v 0 0 0\nt corner 1/1/0 2 10\nv 1 0 0\n", s, &err, "x.obj"));
  EXPECT_EQ(err, "x.obj:2: 't corner' names vertex 2 but there are 2 (indices are 0-based)");
  EXPECT_TRUE(s.positions.empty());  // a failed read leaves an empty soup
  // OBJ skips what it does not know, so anything reads as OBJ: no facets is an error.
  EXPECT_FALSE(read_obj("PK\x03\x04 binary\n\x01\x02\nv 0 0 0\n", s, &err, "x.obj"));
  EXPECT_EQ(err, "x.obj:3: no facets ('f' lines) in 3 lines: not an OBJ mesh");
}

// The crease tag's forms: OpenSubdiv's 2/1/0, the same without the string count (2/1),
// and a chain of N vertices with one sharpness for all its edges or one per edge.
TEST(Obj, CreaseTagForms) {
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  qe::PolygonSoup s;
  std::string err;
  ASSERT_TRUE(read_obj(quad + "t crease 2/1 0 1 2.5\n", s, &err)) << err;
  ASSERT_EQ(s.edge_tags.size(), 1u);
  EXPECT_EQ(s.edge_tags[0].v0, 0u);
  EXPECT_EQ(s.edge_tags[0].v1, 1u);
  EXPECT_EQ(s.edge_tags[0].sharpness, 2.5f);
  ASSERT_TRUE(read_obj(quad + "t crease 3/1/0 0 1 2 10\n", s, &err)) << err;
  ASSERT_EQ(s.edge_tags.size(), 2u);  // 0-1 and 1-2
  EXPECT_EQ(s.edge_tags[1].v0, 1u);
  EXPECT_EQ(s.edge_tags[1].v1, 2u);
  EXPECT_EQ(s.edge_tags[1].sharpness, 10.0f);
  ASSERT_TRUE(read_obj(quad + "t crease 4/3/0 0 1 2 3 1 2 3\n", s, &err)) << err;
  ASSERT_EQ(s.edge_tags.size(), 3u);
  EXPECT_EQ(s.edge_tags[2].sharpness, 3.0f);
  // A chain of 3 vertices has 2 edges: 1 or 2 sharpnesses, not 3; a crease needs 2 vertices.
  EXPECT_FALSE(read_obj(quad + "t crease 3/3/0 0 1 2 1 2 3\n", s, &err));
  EXPECT_NE(err.find("expects argument counts 2/1/0"), std::string::npos) << err;
  EXPECT_FALSE(read_obj(quad + "t crease 1/1/0 0 1\n", s, &err));
  EXPECT_FALSE(read_obj(quad + "t crease 2/1/1 0 1 1 name\n", s, &err));  // no string arguments
}

// Every bad line of an OBJ file is reported, with its line and column, not only the
// first; a crease naming two vertices that share no facet edge is a warning.
TEST(Obj, EveryBadLineIsListed) {
  qe::PolygonSoup s;
  std::vector<ReadError> errors;
  size_t dropped = 0;
  EXPECT_FALSE(read_obj("v 0 0 0\nv 1 0 0\nv 0 1 nan?\nf 1 2 3\nf 1 2 7\nt crease 2/1/0 0 2 1\n"
                        "t crease 2/1/0 0 5 1\nt corner 1/1/0 9 10\n",
                        s, errors, &dropped));
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].line, 3);
  EXPECT_EQ(errors[0].col, 7);
  EXPECT_EQ(errors[0].message, "bad number 'nan?'");
  EXPECT_EQ(errors[1].line, 5);
  EXPECT_EQ(errors[1].col, 7);
  EXPECT_EQ(errors[1].message, "bad vertex index '7'");
  EXPECT_EQ(errors[2].line, 7);
  EXPECT_EQ(errors[2].col, 16);
  EXPECT_EQ(errors[2].message, "'t crease' names vertex 5 but there are 3 (indices are 0-based)");
  EXPECT_EQ(errors[3].line, 8);
  EXPECT_EQ(errors[3].message, "'t corner' names vertex 9 but there are 3 (indices are 0-based)");
  EXPECT_TRUE(s.positions.empty());
  // 0-2 is an edge of the triangle; 0-3 of none: a warning, and the read succeeds.
  EXPECT_TRUE(read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nt crease 2/1/0 0 3 1\n", s, errors, &dropped));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(errors[0].warning);
  EXPECT_EQ(errors[0].line, 6);
  EXPECT_TRUE(s.edge_tags.empty());
  // Past kMaxReadErrors the problems are counted, not kept.
  std::string many = "v 0 0 0\n";
  for (size_t i = 0; i < kMaxReadErrors + 5; ++i) many += "f 1 2 3\n";
  EXPECT_FALSE(read_obj(many, s, errors, &dropped));
  EXPECT_EQ(errors.size(), kMaxReadErrors);
  EXPECT_EQ(dropped, 5u);
}

TEST(Off, RoundTripIsExact) {
  const qe::PolygonSoup s = awkward();
  qe::PolygonSoup back;
  std::string err;
  ASSERT_TRUE(read_off(write_off(s), back, &err)) << err;
  expect_same_geometry(s, back);
  EXPECT_TRUE(read_off("OFF\n# c\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n", back, &err)) << err;
  EXPECT_EQ(back.facet_count(), 1u);
}

TEST(Off, Errors) {
  qe::PolygonSoup s;
  std::string err;
  EXPECT_FALSE(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", s, &err, "a.off"));
  EXPECT_EQ(err, "a.off:6: bad vertex index '7'");
  EXPECT_FALSE(read_off("OFF\n4000000000 1 0\n", s, &err, "a.off"));
  EXPECT_NE(err.find("implausible counts"), std::string::npos);
  EXPECT_FALSE(read_off("PLY\n", s, &err, "a.off"));
  EXPECT_FALSE(read_off("OFF\n3 1 0\n0 0 0\n", s, &err, "a.off"));
  EXPECT_NE(err.find("file ends inside vertex 1"), std::string::npos) << err;
}

TEST(Ply, BinaryRoundTripIsExact) {
  qe::PolygonSoup s = awkward();
  s.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0.6, 0.8, 0}};
  qe::PolygonSoup back;
  std::string err;
  const std::string data = write_ply(s);
  EXPECT_EQ(data.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  ASSERT_TRUE(read_ply(data, back, &err)) << err;
  expect_same_geometry(s, back);
  ASSERT_EQ(back.normals.size(), 4u);
  EXPECT_EQ(back.normals[3], glm::dvec3(0.6, 0.8, 0));
}

TEST(Ply, AsciiWithExtraElementsAndProperties) {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment hi\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement material 1\nproperty list uchar float stuff\n"
      "element face 2\nproperty list uchar int vertex_index\nend_header\n"
      "0 0 0 255\n1 0 0 0\n1 1 0 0\n0 1 0 0\n3 1.5 2 3\n3 0 1 2\n3 0 2 3\n";
  qe::PolygonSoup s;
  std::string err;
  ASSERT_TRUE(read_ply(text, s, &err)) << err;
  EXPECT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.facet_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(Ply, BigEndianBinary) {
  std::string data = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  auto be32 = [&](uint32_t v) { for (int i = 3; i >= 0; --i) data += char((v >> (8 * i)) & 0xff); };
  auto bef = [&](float f) { uint32_t v; std::memcpy(&v, &f, 4); be32(v); };
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 2.5f, 0.f}) bef(c);
  data += char(3);
  be32(0); be32(1); be32(2);
  qe::PolygonSoup s;
  std::string err;
  ASSERT_TRUE(read_ply(data, s, &err)) << err;
  ASSERT_EQ(s.positions.size(), 3u);
  EXPECT_EQ(s.positions[2], glm::dvec3(0, 2.5, 0));
  EXPECT_EQ(s.facet_vertices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(Ply, Errors) {
  qe::PolygonSoup s;
  std::string err;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_FALSE(read_ply(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", s, &err, "p.ply"));
  EXPECT_EQ(err, "p.ply:13: bad vertex index 5.000000 in facet 0");
  EXPECT_FALSE(read_ply(head + "0 0 0\n1 0\n", s, &err, "p.ply"));
  EXPECT_FALSE(read_ply("ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n1\n", s, &err, "p.ply"));
  EXPECT_NE(err.find("more than the file holds"), std::string::npos) << err;
  EXPECT_FALSE(read_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty quux x\nend_header\n", s, &err, "p.ply"));
  EXPECT_EQ(err, "p.ply:4: unknown property type 'quux'");
  EXPECT_FALSE(read_ply("ply\nformat ascii 1.0\n", s, &err, "p.ply"));
  EXPECT_NE(err.find("missing 'end_header'"), std::string::npos);
}

qe::PolygonSoup cube_quads() {
  qe::PolygonSoup s;
  for (int i = 0; i < 8; ++i) s.positions.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  s.add_facet({0, 2, 3, 1});
  s.add_facet({4, 5, 7, 6});
  s.add_facet({0, 1, 5, 4});
  s.add_facet({2, 6, 7, 3});
  s.add_facet({0, 4, 6, 2});
  s.add_facet({1, 3, 7, 5});
  return s;
}

TEST(Stl, BinaryWriteWeldsBackToAClosedMesh) {
  const std::string data = write_stl(cube_quads());
  EXPECT_EQ(data.size(), 84u + 50u * 12u);
  qe::PolygonSoup s;
  std::string err;
  ASSERT_TRUE(read_stl(data, s, &err)) << err;
  EXPECT_EQ(s.positions.size(), 8u);
  EXPECT_EQ(s.facet_count(), 12u);
  qe::Mesh m;
  const qe::BuildReport r = qe::build_mesh(s, m);
  EXPECT_TRUE(r.ok()) << r.summary();
  EXPECT_EQ(m.edge_count(), 18u);
  EXPECT_EQ(qe::euler_characteristic(m), 2);
  EXPECT_EQ(r.boundary_edges, 0u);
}

TEST(Stl, Ascii) {
  const std::string text =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  qe::PolygonSoup s;
  std::string err;
  ASSERT_TRUE(read_stl(text, s, &err)) << err;
  EXPECT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.facet_count(), 2u);
  EXPECT_FALSE(read_stl("solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\nendfacet\n", s, &err, "s.stl"));
  EXPECT_EQ(err, "s.stl:6: a facet needs exactly 3 vertices");
  EXPECT_FALSE(read_stl("garbage", s, &err, "s.stl"));
}

TEST(Files, WriteAndReadEveryFormat) {
  const std::string dir = ::testing::TempDir();
  qe::Mesh cube;
  qe::build_mesh(cube_quads(), cube);
  for (const char* ext : {"obj", "OFF", "ply", "stl"}) {
    const std::string path = dir + "/slv_io_test." + ext;
    std::string err;
    ASSERT_TRUE(write_mesh(cube, path, &err)) << err;
    qe::Mesh back;
    qe::BuildReport r;
    ASSERT_TRUE(read_mesh(path, back, &r, &err)) << err;
    EXPECT_TRUE(r.ok()) << ext << ": " << r.summary();
    EXPECT_EQ(back.vertex_count(), 8u) << ext;
    EXPECT_EQ(qe::euler_characteristic(back), 2) << ext;
    EXPECT_TRUE(qe::check_mesh(back).empty());
    std::remove(path.c_str());
  }
  std::string err;
  EXPECT_FALSE(write_mesh(cube, dir + "/x.dae", &err));
  EXPECT_NE(err.find("unknown mesh format"), std::string::npos);
  qe::PolygonSoup s;
  EXPECT_FALSE(read_soup(dir + "/does-not-exist.obj", s, &err));
  EXPECT_NE(err.find("cannot open"), std::string::npos);
}

// Damaged files: truncations and random byte changes of valid ones. Each reader must
// either succeed with a soup that builds, or fail with a message; never crash.
TEST(Fuzz, DamagedFilesNeverCrash) {
  qe::PolygonSoup base = cube_quads();
  base.edge_tags = {{0, 1, 2.0f}};
  base.vertex_corner.assign(8, 0);
  base.vertex_corner[3] = 1;
  struct Fmt {
    std::string data;
    bool (*read)(std::string_view, qe::PolygonSoup&, std::string*, const std::string&);
  };
  std::vector<Fmt> fmts = {{write_obj(base), read_obj}, {write_off(base), read_off},
                           {write_ply(base), read_ply}, {write_stl(base), read_stl}};
  std::mt19937 rng(7);
  size_t failures = 0, successes = 0;
  for (const Fmt& f : fmts) {
    for (int iter = 0; iter < 400; ++iter) {
      std::string d = f.data;
      if (iter % 3 == 0) d.resize(rng() % (d.size() + 1));
      const int flips = 1 + int(rng() % 4);
      for (int i = 0; i < flips && !d.empty(); ++i) d[rng() % d.size()] = char(rng() % 256);
      qe::PolygonSoup s;
      std::string err;
      if (f.read(d, s, &err, "fuzz")) {
        ++successes;
        qe::Mesh m;
        qe::build_mesh(s, m);
        ASSERT_TRUE(qe::check_mesh(m).empty());
      } else {
        ++failures;
        EXPECT_FALSE(err.empty());
      }
    }
  }
  EXPECT_GT(failures, 100u);
  EXPECT_GT(successes, 100u);
}

}  // namespace
}  // namespace slv::io
