// Object File Format (Geomview OFF).
#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace slv::io {

using detail::append_number;

std::string write_off(const qe::PolygonSoup& s) {
  std::string out = "OFF\n";
  append_number(out, int64_t(s.positions.size()));
  out += ' ';
  append_number(out, int64_t(s.facet_count()));
  out += " 0\n";
  for (const auto& p : s.positions) {
    for (int i = 0; i < 3; ++i) {
      if (i) out += ' ';
      append_number(out, p[i]);
    }
    out += '\n';
  }
  for (size_t f = 0; f < s.facet_count(); ++f) {
    append_number(out, int64_t(s.facet_start[f + 1] - s.facet_start[f]));
    for (uint32_t i = s.facet_start[f]; i < s.facet_start[f + 1]; ++i) {
      out += ' ';
      append_number(out, int64_t(s.facet_vertices[i]));
    }
    out += '\n';
  }
  return out;
}

bool read_off(std::string_view data, qe::PolygonSoup& s, std::string* error, const std::string& name) {
  s.clear();
  detail::Scanner sc(data);
  std::string_view line, rest;
  auto fail = [&](const std::string& msg) {
    if (error) *error = detail::where(name, sc.line()) + msg;
    s.clear();
    return false;
  };
  // Next meaningful token, crossing lines and skipping '#' comments.
  auto next = [&](std::string_view& tok) {
    for (;;) {
      tok = detail::token(rest);
      if (!tok.empty() && tok[0] != '#') return true;
      if (!sc.next_line(line)) return false;
      rest = line;
    }
  };
  std::string_view tok;
  if (!next(tok)) return fail("empty file");
  if (tok != "OFF" && tok != "COFF" && tok != "NOFF" && tok != "CNOFF")
    return fail("not an OFF file (header '" + std::string(tok) + "')");
  const bool vertex_extras = tok != "OFF";
  int64_t nv = 0, nf = 0, ne = 0;
  std::string_view a, b, c;
  if (!next(a) || !next(b) || !next(c) || !detail::parse_int(a, nv) || !detail::parse_int(b, nf) ||
      !detail::parse_int(c, ne))
    return fail("expected the counts 'vertices facets edges'");
  // Every entry takes at least two bytes: larger counts cannot be honest.
  if (nv < 0 || nf < 0 || uint64_t(nv) + uint64_t(nf) > data.size())
    return fail("implausible counts " + std::to_string(nv) + " " + std::to_string(nf));
  s.positions.reserve(size_t(nv));
  for (int64_t i = 0; i < nv; ++i) {
    glm::dvec3 p;
    for (int k = 0; k < 3; ++k) {
      std::string_view t;
      if (!next(t)) return fail("file ends inside vertex " + std::to_string(i));
      if (!detail::parse_double(t, p[k])) return fail("bad coordinate '" + std::string(t) + "'");
    }
    s.positions.push_back(p);
    if (vertex_extras) rest = {};  // colours/normals after the coordinates
  }
  s.facet_start.push_back(0);
  std::vector<uint32_t> face;
  for (int64_t f = 0; f < nf; ++f) {
    std::string_view t;
    int64_t k = 0;
    if (!next(t)) return fail("file ends before facet " + std::to_string(f));
    if (!detail::parse_int(t, k) || k < 3 || uint64_t(k) > data.size())
      return fail("bad facet size '" + std::string(t) + "'");
    face.clear();
    for (int64_t i = 0; i < k; ++i) {
      int64_t v = 0;
      if (!next(t)) return fail("file ends inside facet " + std::to_string(f));
      if (!detail::parse_int(t, v) || v < 0 || v >= nv) return fail("bad vertex index '" + std::string(t) + "'");
      face.push_back(uint32_t(v));
    }
    s.add_facet(face.data(), face.size());
    rest = {};  // an optional colour follows the indices
  }
  return true;
}

}  // namespace slv::io
