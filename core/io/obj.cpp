// Wavefront OBJ with OpenSubdiv's crease/corner tags (see mesh_io.h).
#include <cmath>

#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace slv::io {

using detail::append_number;

std::string write_obj(const qe::PolygonSoup& s) {
  std::string out;
  out.reserve(s.positions.size() * 48 + s.facet_vertices.size() * 8 + 64);
  out += "# slideview\n";
  auto triple = [&](const char* tag, const glm::dvec3& p) {
    out += tag;
    for (int i = 0; i < 3; ++i) {
      out += ' ';
      append_number(out, p[i]);
    }
    out += '\n';
  };
  for (const auto& p : s.positions) triple("v", p);
  const bool normals = s.normals.size() == s.positions.size() && !s.normals.empty();
  const bool tex = s.texcoords.size() == s.positions.size() && !s.texcoords.empty();
  if (tex)
    for (const auto& t : s.texcoords) {
      out += "vt ";
      append_number(out, t.x);
      out += ' ';
      append_number(out, t.y);
      out += '\n';
    }
  if (normals)
    for (const auto& n : s.normals) triple("vn", n);
  for (size_t f = 0; f < s.facet_count(); ++f) {
    out += 'f';
    for (uint32_t i = s.facet_start[f]; i < s.facet_start[f + 1]; ++i) {
      const int64_t v = int64_t(s.facet_vertices[i]) + 1;
      out += ' ';
      append_number(out, v);
      if (tex || normals) {
        out += '/';
        if (tex) append_number(out, v);
        if (normals) {
          out += '/';
          append_number(out, v);
        }
      }
    }
    out += '\n';
  }
  for (const qe::EdgeTag& t : s.edge_tags) {
    if (t.sharpness == 0.0f) continue;
    out += "t crease 2/1/0 ";
    append_number(out, int64_t(t.v0));
    out += ' ';
    append_number(out, int64_t(t.v1));
    out += ' ';
    append_number(out, t.sharpness);
    out += '\n';
  }
  for (size_t v = 0; v < s.positions.size(); ++v) {
    const bool corner = v < s.vertex_corner.size() && s.vertex_corner[v];
    const float sharp = v < s.vertex_sharpness.size() ? s.vertex_sharpness[v] : 0.0f;
    if (!corner && sharp == 0.0f) continue;
    out += "t corner 1/1/0 ";
    append_number(out, int64_t(v));
    out += ' ';
    append_number(out, corner ? 10.0f : sharp);
    out += '\n';
  }
  return out;
}

namespace {

// "v", "v/t", "v//n", "v/t/n": returns the 0-based vertex index.
bool face_index(std::string_view tok, size_t nv, uint32_t& out) {
  const size_t slash = tok.find('/');
  int64_t i = 0;
  if (!detail::parse_int(tok.substr(0, slash), i) || i == 0) return false;
  if (i < 0) i += int64_t(nv);  // relative: -1 is the last vertex so far
  else i -= 1;
  if (i < 0 || i >= int64_t(nv)) return false;
  out = uint32_t(i);
  return true;
}

}  // namespace

bool read_obj(std::string_view data, qe::PolygonSoup& s, std::string* error, const std::string& name) {
  s.clear();
  detail::Scanner sc(data);
  std::string_view line;
  std::vector<uint32_t> face;
  std::vector<glm::dvec3> vn;
  bool any_corner = false;
  struct Corner { uint32_t v; float sharpness; int line; };
  std::vector<Corner> corners;
  auto fail = [&](const std::string& msg) {
    if (error) *error = detail::where(name, sc.line()) + msg;
    s.clear();
    return false;
  };
  while (sc.next_line(line)) {
    std::string_view rest = line;
    const std::string_view key = detail::token(rest);
    if (key.empty() || key[0] == '#') continue;
    if (key == "v" || key == "vn" || key == "vt") {
      double c[3] = {0, 0, 0};
      const int need = key == "vt" ? 1 : 3;
      int got = 0;
      for (; got < 3; ++got) {
        const std::string_view t = detail::token(rest);
        if (t.empty()) break;
        if (!detail::parse_double(t, c[got])) return fail("bad number '" + std::string(t) + "'");
      }
      if (got < need) return fail("'" + std::string(key) + "' needs " + std::to_string(need) + " numbers");
      if (key == "v") s.positions.push_back({c[0], c[1], c[2]});
      else if (key == "vn") vn.push_back({c[0], c[1], c[2]});
      // vt is accepted and ignored: texture indices need not match vertex indices.
    } else if (key == "f") {
      face.clear();
      for (std::string_view t = detail::token(rest); !t.empty(); t = detail::token(rest)) {
        uint32_t v;
        if (!face_index(t, s.positions.size(), v)) return fail("bad vertex index '" + std::string(t) + "'");
        face.push_back(v);
      }
      if (face.size() < 3) return fail("a facet needs at least 3 vertices");
      s.add_facet(face.data(), face.size());
    } else if (key == "t") {
      const std::string_view tag = detail::token(rest);
      const std::string_view counts = detail::token(rest);
      if (tag != "crease" && tag != "corner") continue;  // other tags: ignored
      const bool crease = tag == "crease";
      if (counts != (crease ? "2/1/0" : "1/1/0"))
        return fail("'t " + std::string(tag) + "' expects argument counts " + (crease ? "2/1/0" : "1/1/0"));
      int64_t a = 0, b = 0;
      double sharp = 0;
      if (!detail::parse_int(detail::token(rest), a) || (crease && !detail::parse_int(detail::token(rest), b)) ||
          !detail::parse_double(detail::token(rest), sharp))
        return fail("malformed 't " + std::string(tag) + "' line");
      if (a < 0 || b < 0 || !std::isfinite(sharp) || sharp < 0)
        return fail("negative index or bad sharpness in 't " + std::string(tag) + "'");
      if (crease) {
        s.edge_tags.push_back({uint32_t(a), uint32_t(b), float(sharp)});
      } else {
        corners.push_back({uint32_t(a), float(sharp), sc.line()});
        any_corner = true;
      }
    }
    // Other statements (o, g, s, usemtl, mtllib, l, ...) are ignored.
  }
  if (s.facet_start.empty()) s.facet_start.push_back(0);
  if (!vn.empty() && vn.size() == s.positions.size()) s.normals = std::move(vn);
  if (any_corner) {
    s.vertex_corner.assign(s.positions.size(), 0);
    s.vertex_sharpness.assign(s.positions.size(), 0.0f);
    for (auto [v, sharp, line] : corners) {
      if (v >= s.positions.size()) {
        if (error)
          *error = detail::where(name, line) + "'t corner' names vertex " + std::to_string(v) + " but there are " +
                   std::to_string(s.positions.size()) + " (indices are 0-based)";
        s.clear();
        return false;
      }
      if (sharp >= 10.0f) s.vertex_corner[v] = 1;
      else s.vertex_sharpness[v] = sharp;
    }
  }
  // OBJ ignores what it does not know, so any file (binary data, another format) reads
  // as an OBJ without facets: say so instead of making an empty mesh.
  if (s.facet_count() == 0)
    return fail("no facets ('f' lines) in " + std::to_string(sc.line()) + " lines: not an OBJ mesh");
  return true;
}

}  // namespace slv::io
