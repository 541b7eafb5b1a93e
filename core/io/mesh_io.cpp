// Format dispatch and file access for the mesh readers and writers.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "io/mesh_io.h"

namespace slv::io {

Format format_from_path(const std::string& path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos) return Format::Unknown;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == "obj") return Format::Obj;
  if (ext == "ply") return Format::Ply;
  if (ext == "off") return Format::Off;
  if (ext == "stl") return Format::Stl;
  return Format::Unknown;
}

namespace {

bool set_error(std::string* error, std::string msg) {
  if (error) *error = std::move(msg);
  return false;
}

bool read_file(const std::string& path, std::string& out, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return set_error(error, path + ": cannot open: " + std::strerror(errno));
  out.clear();
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  const bool bad = std::ferror(f);
  std::fclose(f);
  if (bad) return set_error(error, path + ": read error");
  return true;
}

bool write_file(const std::string& path, const std::string& data, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return set_error(error, path + ": cannot create: " + std::strerror(errno));
  const bool ok = std::fwrite(data.data(), 1, data.size(), f) == data.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) return set_error(error, path + ": write error");
  return true;
}

const char* kFormats = "(expected .obj, .ply, .off or .stl)";

}  // namespace

bool write_soup(const qe::PolygonSoup& soup, const std::string& path, std::string* error) {
  std::string data;
  switch (format_from_path(path)) {
    case Format::Obj: data = write_obj(soup); break;
    case Format::Ply: data = write_ply(soup); break;
    case Format::Off: data = write_off(soup); break;
    case Format::Stl: data = write_stl(soup); break;
    default: return set_error(error, path + ": unknown mesh format " + kFormats);
  }
  return write_file(path, data, error);
}

bool write_mesh(const qe::Mesh& mesh, const std::string& path, std::string* error) {
  return write_soup(qe::mesh_to_soup(mesh), path, error);
}

bool read_soup(const std::string& path, qe::PolygonSoup& soup, std::string* error) {
  const Format fmt = format_from_path(path);
  if (fmt == Format::Unknown) return set_error(error, path + ": unknown mesh format " + kFormats);
  std::string data;
  if (!read_file(path, data, error)) return false;
  switch (fmt) {
    case Format::Obj: return read_obj(data, soup, error, path);
    case Format::Ply: return read_ply(data, soup, error, path);
    case Format::Off: return read_off(data, soup, error, path);
    default: return read_stl(data, soup, error, path);
  }
}

bool read_soup(const std::string& path, qe::PolygonSoup& soup, std::vector<ReadError>& errors, size_t* dropped) {
  errors.clear();
  if (dropped) *dropped = 0;
  std::string data, error;
  if (format_from_path(path) == Format::Obj) {
    if (!read_file(path, data, &error)) {
      errors.push_back({0, 0, error.substr(std::min(error.size(), path.size() + 2))});
      return false;
    }
    return read_obj(data, soup, errors, dropped);
  }
  if (read_soup(path, soup, &error)) return true;
  // The readers' messages start with "path:LINE: " (detail::where) or "path: ".
  ReadError e;
  std::string_view m = error;
  if (m.substr(0, path.size() + 1) == path + ":") {
    m.remove_prefix(path.size() + 1);
    size_t digits = 0;
    while (digits < m.size() && std::isdigit(static_cast<unsigned char>(m[digits]))) ++digits;
    if (digits > 0 && digits < m.size() && m[digits] == ':') {
      e.line = std::atoi(std::string(m.substr(0, digits)).c_str());
      m.remove_prefix(digits + 1);
    }
    while (!m.empty() && m[0] == ' ') m.remove_prefix(1);
  }
  e.message = std::string(m);
  errors.push_back(std::move(e));
  return false;
}

bool read_mesh(const std::string& path, qe::Mesh& mesh, qe::BuildReport* report, std::string* error) {
  qe::PolygonSoup soup;
  if (!read_soup(path, soup, error)) return false;
  const qe::BuildReport r = qe::build_mesh(soup, mesh);
  if (report) *report = r;
  return true;
}

}  // namespace slv::io
