// Wavefront OBJ with OpenSubdiv's crease/corner tags (see mesh_io.h).
#include <algorithm>
#include <cmath>
#include <set>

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

// Reads to the end of the file, so a broken file shows every bad line at once (up to
// kMaxReadErrors of them; `dropped` counts the rest). A bad line does not shift the
// ones after it: a 'v' line with a bad number still counts as a vertex, so later
// facets keep their meaning and are checked against the right vertex count.
bool read_obj(std::string_view data, qe::PolygonSoup& s, std::vector<ReadError>& errors, size_t* dropped) {
  s.clear();
  errors.clear();
  if (dropped) *dropped = 0;
  detail::Scanner sc(data);
  std::string_view line;
  std::vector<uint32_t> face;
  std::vector<glm::dvec3> vn;
  bool any_corner = false;
  struct Tagged { uint32_t v0, v1; float sharpness; int line, col; };
  struct Corner { uint32_t v; float sharpness; int line, col; };
  std::vector<Tagged> creases;
  std::vector<Corner> corners;
  size_t n_errors = 0;
  auto col_of = [&](std::string_view tok) { return int(tok.data() - line.data()) + 1; };
  auto add = [&](int ln, int col, std::string msg, bool warning = false) {
    if (!warning) ++n_errors;
    if (errors.size() < kMaxReadErrors) errors.push_back({ln, col, std::move(msg), warning});
    else if (dropped) ++*dropped;
  };
  auto bad = [&](std::string_view at, std::string msg) { add(sc.line(), col_of(at), std::move(msg)); };
  while (sc.next_line(line)) {
    std::string_view rest = line;
    const std::string_view key = detail::token(rest);
    if (key.empty() || key[0] == '#') continue;
    if (key == "v" || key == "vn" || key == "vt") {
      double c[3] = {0, 0, 0};
      const int need = key == "vt" ? 1 : 3;
      int got = 0;
      bool ok = true;
      for (; got < 3; ++got) {
        const std::string_view t = detail::token(rest);
        if (t.empty()) break;
        if (!detail::parse_double(t, c[got])) {
          bad(t, "bad number '" + std::string(t) + "'");
          ok = false;
          break;
        }
      }
      if (ok && got < need) {
        std::string msg(1, '\'');  // built in steps: GCC 12 warns falsely (-Wrestrict) on "'" + string
        msg.append(key).append("' needs ").append(std::to_string(need)).append(" numbers");
        bad(key, std::move(msg));
      }
      if (key == "v") s.positions.push_back({c[0], c[1], c[2]});
      else if (key == "vn") vn.push_back({c[0], c[1], c[2]});
      // vt is accepted and ignored: texture indices need not match vertex indices.
    } else if (key == "f") {
      face.clear();
      bool ok = true;
      for (std::string_view t = detail::token(rest); !t.empty(); t = detail::token(rest)) {
        uint32_t v;
        if (!face_index(t, s.positions.size(), v)) {
          bad(t, "bad vertex index '" + std::string(t) + "'");
          ok = false;
          break;
        }
        face.push_back(v);
      }
      if (!ok) continue;
      if (face.size() < 3) bad(key, "a facet needs at least 3 vertices");
      else s.add_facet(face.data(), face.size());
    } else if (key == "t") {
      const std::string_view tag = detail::token(rest);
      const std::string_view counts = detail::token(rest);
      if (tag != "crease" && tag != "corner") continue;  // other tags: ignored
      const bool crease = tag == "crease";
      // Counts "ints/floats[/strings]": a crease is a chain of N >= 2 vertices with one
      // sharpness for all its edges or one per edge (RenderMan's crease tag, which
      // OpenSubdiv writes as 2/1/0 for a single edge); a corner is 1/1.
      int64_t n_int = 0, n_float = 0, n_str = 0;
      const size_t s1 = counts.find('/'), s2 = s1 == std::string_view::npos ? s1 : counts.find('/', s1 + 1);
      bool counts_ok = s1 != std::string_view::npos &&
                       detail::parse_int(counts.substr(0, s1), n_int) &&
                       detail::parse_int(counts.substr(s1 + 1, s2 == std::string_view::npos ? s2 : s2 - s1 - 1), n_float) &&
                       (s2 == std::string_view::npos || detail::parse_int(counts.substr(s2 + 1), n_str)) && n_str == 0;
      if (crease) counts_ok = counts_ok && n_int >= 2 && n_int <= 1 << 20 && (n_float == 1 || n_float == n_int - 1);
      else counts_ok = counts_ok && n_int == 1 && n_float == 1;
      if (!counts_ok) {
        bad(counts.empty() ? tag : counts, "'t " + std::string(tag) + "' expects argument counts " +
                                               (crease ? "2/1/0 (or N/1/0, N/N-1/0 for a chain of N vertices)" : "1/1/0") +
                                               "; found '" + std::string(counts) + "'");
        continue;
      }
      std::vector<std::pair<int64_t, std::string_view>> ids;
      std::vector<double> sharp;
      bool ok = true;
      for (int64_t i = 0; i < n_int && ok; ++i) {
        const std::string_view t = detail::token(rest);
        int64_t v = 0;
        if (!detail::parse_int(t, v) || v < 0) {
          bad(t.empty() ? tag : t, t.empty() ? "malformed 't " + std::string(tag) + "' line: " + std::to_string(n_int) +
                                                   " vertex indices expected"
                                             : "'t " + std::string(tag) + "': bad vertex index '" + std::string(t) +
                                                   "' (0-based indices expected)");
          ok = false;
        }
        ids.push_back({v, t});
      }
      for (int64_t i = 0; i < n_float && ok; ++i) {
        const std::string_view t = detail::token(rest);
        double x = 0;
        if (!detail::parse_double(t, x) || !std::isfinite(x) || x < 0) {
          bad(t.empty() ? tag : t, t.empty() ? "malformed 't " + std::string(tag) + "' line: a sharpness expected"
                                             : "'t " + std::string(tag) + "': bad sharpness '" + std::string(t) +
                                                   "' (a number >= 0 expected)");
          ok = false;
        }
        sharp.push_back(x);
      }
      if (!ok) continue;
      if (crease) {
        for (size_t i = 0; i + 1 < ids.size(); ++i)
          creases.push_back({uint32_t(ids[i].first), uint32_t(ids[i + 1].first),
                             float(sharp.size() == 1 ? sharp[0] : sharp[i]), sc.line(), col_of(ids[i].second)});
      } else {
        corners.push_back({uint32_t(ids[0].first), float(sharp[0]), sc.line(), col_of(ids[0].second)});
        any_corner = true;
      }
    }
    // Other statements (o, g, s, usemtl, mtllib, l, ...) are ignored.
  }
  if (s.facet_start.empty()) s.facet_start.push_back(0);
  if (!vn.empty() && vn.size() == s.positions.size()) s.normals = std::move(vn);
  const size_t nv = s.positions.size();
  auto out_of_range = [&](const char* tag, uint32_t v) {
    return std::string("'t ") + tag + "' names vertex " + std::to_string(v) + " but there are " + std::to_string(nv) +
           " (indices are 0-based)";
  };
  // A crease between two vertices that share no facet edge would be dropped when the
  // mesh is built: say where it was written.
  std::set<std::pair<uint32_t, uint32_t>> facet_edges;
  if (!creases.empty())
    for (size_t f = 0; f < s.facet_count(); ++f)
      for (uint32_t i = s.facet_start[f]; i < s.facet_start[f + 1]; ++i) {
        uint32_t a = s.facet_vertices[i], b = s.facet_vertices[i + 1 == s.facet_start[f + 1] ? s.facet_start[f] : i + 1];
        facet_edges.insert({std::min(a, b), std::max(a, b)});
      }
  for (const Tagged& t : creases) {
    if (t.v0 >= nv || t.v1 >= nv) {
      add(t.line, t.col, out_of_range("crease", t.v0 >= nv ? t.v0 : t.v1));
    } else if (!facet_edges.count({std::min(t.v0, t.v1), std::max(t.v0, t.v1)})) {
      add(t.line, t.col, "'t crease': vertices " + std::to_string(t.v0) + " and " + std::to_string(t.v1) +
                             " are not the ends of an edge of any facet; the crease is ignored", true);
    } else {
      s.edge_tags.push_back({t.v0, t.v1, t.sharpness});
    }
  }
  if (any_corner) {
    s.vertex_corner.assign(nv, 0);
    s.vertex_sharpness.assign(nv, 0.0f);
    for (const Corner& c : corners) {
      if (c.v >= nv) {
        add(c.line, c.col, out_of_range("corner", c.v));
        continue;
      }
      if (c.sharpness >= 10.0f) s.vertex_corner[c.v] = 1;
      else s.vertex_sharpness[c.v] = c.sharpness;
    }
  }
  // OBJ ignores what it does not know, so any file (binary data, another format) reads
  // as an OBJ without facets: say so instead of making an empty mesh.
  if (n_errors == 0 && s.facet_count() == 0)
    add(sc.line(), 0, "no facets ('f' lines) in " + std::to_string(sc.line()) + " lines: not an OBJ mesh");
  if (n_errors > 0) {
    s.clear();
    return false;
  }
  return true;
}

bool read_obj(std::string_view data, qe::PolygonSoup& s, std::string* error, const std::string& name) {
  std::vector<ReadError> errors;
  if (read_obj(data, s, errors, nullptr)) return true;
  for (const ReadError& e : errors)
    if (!e.warning) {
      if (error) *error = detail::where(name, e.line) + e.message;
      break;
    }
  return false;
}

}  // namespace slv::io
