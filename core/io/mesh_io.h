// Mesh import and export: OBJ, PLY, OFF, STL.
//
// Writers take a qe::Mesh (its facets; holes are not written) and write coordinates
// with round-trip precision (shortest std::to_chars form: reading gives the same
// double). Readers produce a PolygonSoup; build it with qe::build_mesh (read_mesh does
// both). Errors never throw: the functions return false with "path:line: message".
//
//   OBJ  v / vn / vt / f (v, v/t, v//n, v/t/n, negative = relative), plus the
//        OpenSubdiv shape tags, with 0-based vertex indices as OpenSubdiv writes them:
//          t crease 2/1/0 v0 v1 s   edge sharpness s (>= 10: infinitely sharp); also
//                                   2/1 (no string count) and N/1/0 or N/N-1/0: a
//                                   chain of N vertices, one sharpness or one per edge
//          t corner 1/1/0 v s       vertex sharpness s; s >= 10 is a corner vertex
//        (corner vertices are written with s = 10). Other tags are ignored.
//   PLY  read: ascii, binary_little_endian, binary_big_endian; vertex x y z (and
//        nx ny nz), face vertex_indices / vertex_index lists; other elements skipped.
//        write: binary_little_endian, double coordinates, int index lists.
//   OFF  read/write (OFF, COFF, NOFF headers; colours after a face are ignored).
//   STL  read: ascii and binary, identical vertices welded (exact float match);
//        write: binary, facets fan-triangulated, float32 (the format's precision).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "quadedge/builder.h"
#include "quadedge/mesh.h"

namespace slv::io {

enum class Format { Unknown, Obj, Ply, Off, Stl };
Format format_from_path(const std::string& path);  // by extension, case-insensitive

bool write_mesh(const qe::Mesh& mesh, const std::string& path, std::string* error);
bool write_soup(const qe::PolygonSoup& soup, const std::string& path, std::string* error);
bool read_soup(const std::string& path, qe::PolygonSoup& soup, std::string* error);
// read_soup + build_mesh; `report` may be null.
bool read_mesh(const std::string& path, qe::Mesh& mesh, qe::BuildReport* report, std::string* error);

// The same, in memory. `name` is used in error messages.
std::string write_obj(const qe::PolygonSoup& soup);
std::string write_off(const qe::PolygonSoup& soup);
std::string write_ply(const qe::PolygonSoup& soup);  // binary little-endian
std::string write_stl(const qe::PolygonSoup& soup);  // binary
bool read_obj(std::string_view data, qe::PolygonSoup& soup, std::string* error, const std::string& name = "<obj>");
bool read_off(std::string_view data, qe::PolygonSoup& soup, std::string* error, const std::string& name = "<off>");
bool read_ply(std::string_view data, qe::PolygonSoup& soup, std::string* error, const std::string& name = "<ply>");
bool read_stl(std::string_view data, qe::PolygonSoup& soup, std::string* error, const std::string& name = "<stl>");

// One problem of a mesh file, where it is: 1-based line and column (0: unknown).
// Warnings (a crease tag naming no edge) do not fail the read.
struct ReadError {
  int line = 0, col = 0;
  std::string message;
  bool warning = false;
};
constexpr size_t kMaxReadErrors = 1000;  // kept; the rest are only counted
// OBJ read to the end: every bad line is reported, not only the first.
bool read_obj(std::string_view data, qe::PolygonSoup& soup, std::vector<ReadError>& errors, size_t* dropped);
// read_soup with located problems: OBJ lists them all; the other formats stop at their
// first (a binary or counted layout cannot be resumed after a bad record). A file that
// cannot be opened is one problem at line 0.
bool read_soup(const std::string& path, qe::PolygonSoup& soup, std::vector<ReadError>& errors, size_t* dropped);

}  // namespace slv::io
