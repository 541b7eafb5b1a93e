// Stanford PLY: ascii and binary read, binary little-endian write.
#include <bit>
#include <cstring>

#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace slv::io {

namespace {

enum class Type { I8, U8, I16, U16, I32, U32, F32, F64, Bad };

Type type_of(std::string_view t) {
  if (t == "char" || t == "int8") return Type::I8;
  if (t == "uchar" || t == "uint8") return Type::U8;
  if (t == "short" || t == "int16") return Type::I16;
  if (t == "ushort" || t == "uint16") return Type::U16;
  if (t == "int" || t == "int32") return Type::I32;
  if (t == "uint" || t == "uint32") return Type::U32;
  if (t == "float" || t == "float32") return Type::F32;
  if (t == "double" || t == "float64") return Type::F64;
  return Type::Bad;
}

size_t size_of(Type t) {
  switch (t) {
    case Type::I8: case Type::U8: return 1;
    case Type::I16: case Type::U16: return 2;
    case Type::I32: case Type::U32: case Type::F32: return 4;
    case Type::F64: return 8;
    default: return 0;
  }
}

struct Property {
  std::string name;
  Type type = Type::Bad;
  bool list = false;
  Type count_type = Type::Bad;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> props;
};

// Reads values one by one from the body, in whichever encoding the header named.
class Body {
 public:
  enum Encoding { Ascii, Little, Big };
  Body(std::string_view data, Encoding enc) : data_(data), enc_(enc) {}
  bool read(Type t, double& v) {
    if (enc_ == Ascii) {
      std::string_view tok = next_token();
      return !tok.empty() && detail::parse_double(tok, v);
    }
    const size_t n = size_of(t);
    if (pos_ + n > data_.size()) return false;
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if ((enc_ == Big) == (std::endian::native == std::endian::little))
      for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::I8: { int8_t x; std::memcpy(&x, b, 1); v = x; break; }
      case Type::U8: v = b[0]; break;
      case Type::I16: { int16_t x; std::memcpy(&x, b, 2); v = x; break; }
      case Type::U16: { uint16_t x; std::memcpy(&x, b, 2); v = x; break; }
      case Type::I32: { int32_t x; std::memcpy(&x, b, 4); v = x; break; }
      case Type::U32: { uint32_t x; std::memcpy(&x, b, 4); v = x; break; }
      case Type::F32: { float x; std::memcpy(&x, b, 4); v = x; break; }
      case Type::F64: { double x; std::memcpy(&x, b, 8); v = x; break; }
      default: return false;
    }
    return true;
  }
  size_t remaining() const { return data_.size() - std::min(pos_, data_.size()); }
  int line() const { return line_; }

 private:
  std::string_view next_token() {
    for (;;) {
      while (pos_ < data_.size() && (detail::is_space(data_[pos_]) || data_[pos_] == '\n')) {
        if (data_[pos_] == '\n') ++line_;
        ++pos_;
      }
      const size_t b = pos_;
      while (pos_ < data_.size() && !detail::is_space(data_[pos_]) && data_[pos_] != '\n') ++pos_;
      return data_.substr(b, pos_ - b);
    }
  }
  std::string_view data_;
  Encoding enc_;
  size_t pos_ = 0;
  int line_ = 0;
};

void put(std::string& out, const void* p, size_t n) { out.append(static_cast<const char*>(p), n); }

}  // namespace

std::string write_ply(const qe::PolygonSoup& s) {
  const bool normals = !s.normals.empty() && s.normals.size() == s.positions.size();
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment slideview\nelement vertex ";
  out += std::to_string(s.positions.size());
  out += "\nproperty double x\nproperty double y\nproperty double z\n";
  if (normals) out += "property double nx\nproperty double ny\nproperty double nz\n";
  out += "element face " + std::to_string(s.facet_count());
  out += "\nproperty list int int vertex_indices\nend_header\n";
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");
  for (size_t v = 0; v < s.positions.size(); ++v) {
    put(out, &s.positions[v], 24);
    if (normals) put(out, &s.normals[v], 24);
  }
  for (size_t f = 0; f < s.facet_count(); ++f) {
    const int32_t n = int32_t(s.facet_start[f + 1] - s.facet_start[f]);
    put(out, &n, 4);
    for (uint32_t i = s.facet_start[f]; i < s.facet_start[f + 1]; ++i) {
      const int32_t v = int32_t(s.facet_vertices[i]);
      put(out, &v, 4);
    }
  }
  return out;
}

bool read_ply(std::string_view data, qe::PolygonSoup& s, std::string* error, const std::string& name) {
  s.clear();
  detail::Scanner sc(data);
  std::string_view line;
  auto fail_at = [&](int ln, const std::string& msg) {
    if (error) *error = detail::where(name, ln) + msg;
    s.clear();
    return false;
  };
  auto fail = [&](const std::string& msg) { return fail_at(sc.line(), msg); };
  if (!sc.next_line(line) || detail::token(line) != "ply") return fail("not a PLY file ('ply' expected)");
  Body::Encoding enc = Body::Ascii;
  bool have_format = false, ended = false;
  std::vector<Element> elements;
  while (!ended && sc.next_line(line)) {
    std::string_view rest = line;
    const std::string_view key = detail::token(rest);
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      const std::string_view f = detail::token(rest);
      if (f == "ascii") enc = Body::Ascii;
      else if (f == "binary_little_endian") enc = Body::Little;
      else if (f == "binary_big_endian") enc = Body::Big;
      else return fail("unknown format '" + std::string(f) + "'");
      have_format = true;
    } else if (key == "element") {
      Element e;
      e.name = std::string(detail::token(rest));
      int64_t n = -1;
      if (!detail::parse_int(detail::token(rest), n) || n < 0) return fail("bad element count");
      e.count = uint64_t(n);
      elements.push_back(std::move(e));
    } else if (key == "property") {
      if (elements.empty()) return fail("'property' before any 'element'");
      Property p;
      std::string_view t = detail::token(rest);
      if (t == "list") {
        p.list = true;
        p.count_type = type_of(detail::token(rest));
        t = detail::token(rest);
        if (p.count_type == Type::Bad || p.count_type == Type::F32 || p.count_type == Type::F64)
          return fail("bad list count type");
      }
      p.type = type_of(t);
      if (p.type == Type::Bad) return fail("unknown property type '" + std::string(t) + "'");
      p.name = std::string(detail::token(rest));
      elements.back().props.push_back(std::move(p));
    } else if (key == "end_header") {
      ended = true;
    } else {
      return fail("unexpected header line '" + std::string(key) + "'");
    }
  }
  if (!ended) return fail("missing 'end_header'");
  if (!have_format) return fail("missing 'format'");
  const int body_line = sc.line();
  Body body(data.substr(std::min(sc.offset(), data.size())), enc);
  auto body_fail = [&](const std::string& msg) {
    return fail_at(enc == Body::Ascii ? body_line + body.line() + 1 : body_line, msg);
  };
  s.facet_start.push_back(0);
  std::vector<uint32_t> face;
  bool have_vertices = false;
  for (const Element& e : elements) {
    // Every record takes at least one byte (binary) or two (ascii): reject lies early.
    size_t min_record = 0;
    for (const Property& p : e.props) min_record += p.list ? size_of(p.count_type) : size_of(p.type);
    if (enc == Body::Ascii) min_record = 2 * e.props.size();
    if (min_record && e.count > body.remaining() / min_record)
      return body_fail("element '" + e.name + "' claims " + std::to_string(e.count) + " records, more than the file holds");
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int xi[3] = {-1, -1, -1}, ni[3] = {-1, -1, -1}, list_i = -1;
    for (int i = 0; i < int(e.props.size()); ++i) {
      const std::string& n = e.props[i].name;
      for (int k = 0; k < 3; ++k) {
        if (n == std::string(1, char('x' + k)) && !e.props[i].list) xi[k] = i;
        if (n == std::string("n") + char('x' + k) && !e.props[i].list) ni[k] = i;
      }
      if ((n == "vertex_indices" || n == "vertex_index") && e.props[i].list) list_i = i;
    }
    if (is_vertex) {
      if (xi[0] < 0 || xi[1] < 0 || xi[2] < 0) return fail_at(body_line, "vertex element without x, y, z");
      s.positions.reserve(e.count);
      have_vertices = true;
    }
    if (is_face && list_i < 0) return fail_at(body_line, "face element without a vertex_indices list");
    const bool want_normals = is_vertex && ni[0] >= 0 && ni[1] >= 0 && ni[2] >= 0;
    for (uint64_t r = 0; r < e.count; ++r) {
      glm::dvec3 p(0.0), n(0.0);
      for (int i = 0; i < int(e.props.size()); ++i) {
        const Property& pr = e.props[i];
        double v = 0;
        if (pr.list) {
          double cnt = 0;
          if (!body.read(pr.count_type, cnt) || cnt < 0 || cnt > double(body.remaining()))
            return body_fail("bad list length in element '" + e.name + "'");
          const size_t k = size_t(cnt);
          if (i == list_i) face.clear();
          for (size_t j = 0; j < k; ++j) {
            if (!body.read(pr.type, v)) return body_fail("file ends inside element '" + e.name + "'");
            if (i == list_i) {
              if (!have_vertices || v < 0 || v >= double(s.positions.size()) || v != double(int64_t(v)))
                return body_fail("bad vertex index " + std::to_string(v) + " in facet " + std::to_string(r));
              face.push_back(uint32_t(v));
            }
          }
          continue;
        }
        if (!body.read(pr.type, v)) return body_fail("file ends inside element '" + e.name + "'");
        for (int k = 0; k < 3; ++k) {
          if (i == xi[k]) p[k] = v;
          if (i == ni[k]) n[k] = v;
        }
      }
      if (is_vertex) {
        s.positions.push_back(p);
        if (want_normals) s.normals.push_back(n);
      } else if (is_face) {
        s.add_facet(face.data(), face.size());
      }
    }
  }
  return true;
}

}  // namespace slv::io
