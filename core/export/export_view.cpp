#include "export/export_view.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace slv::exporter {

namespace {

bool same_material(const scene::Material& a, const scene::Material& b) {
  return a.color == b.color && a.ka == b.ka && a.kd == b.kd && a.ks == b.ks && a.exponent == b.exponent &&
         a.metallic == b.metallic;
}

int material_index(std::vector<scene::Material>& list, const scene::Material& m) {
  for (size_t i = 0; i < list.size(); ++i)
    if (same_material(list[i], m)) return static_cast<int>(i);
  list.push_back(m);
  return static_cast<int>(list.size() - 1);
}

// The item's triangles cut into parts by the batches' surfaces (MeshBuffers::Batch),
// with triangles whose indices leave the vertex array dropped: a writer can index
// without checking again.
std::vector<ExportItem::Part> item_parts(const scene::DrawItem& it, const scene::Frame& frame,
                                         std::vector<scene::Material>& materials) {
  const draw::MeshBuffers& m = *it.mesh;
  const size_t total = m.triangles.size() / 3;
  std::vector<draw::MeshBuffers::Batch> batches = m.batches;
  if (batches.empty()) batches.push_back({0, static_cast<uint32_t>(total), -1});
  std::vector<ExportItem::Part> parts;
  for (const auto& b : batches) {
    if (b.first_triangle >= total) continue;
    const size_t end = std::min<size_t>(total, size_t(b.first_triangle) + b.triangle_count);
    const bool own = b.surface >= 0 && static_cast<size_t>(b.surface) < frame.materials.size();
    const int mat = material_index(materials, own ? frame.materials[static_cast<size_t>(b.surface)] : it.material);
    for (size_t t = b.first_triangle; t < end;) {
      // A run of valid triangles.
      auto valid = [&](size_t k) {
        return m.triangles[3 * k] < m.positions.size() && m.triangles[3 * k + 1] < m.positions.size() &&
               m.triangles[3 * k + 2] < m.positions.size();
      };
      while (t < end && !valid(t)) ++t;
      size_t s = t;
      while (t < end && valid(t)) ++t;
      if (t > s) parts.push_back({static_cast<uint32_t>(s), static_cast<uint32_t>(t - s), mat});
    }
  }
  return parts;
}

}  // namespace

size_t ExportItem::triangle_count() const {
  size_t n = 0;
  for (const Part& p : parts) n += p.triangle_count;
  return n;
}

bool ExportItem::mirrors() const { return glm::determinant(glm::dmat3(model)) < 0.0; }

size_t ExportView::triangle_count() const {
  size_t n = 0;
  for (const ExportItem& it : items) n += it.triangle_count();
  return n;
}

size_t ExportView::vertex_count() const {
  size_t n = 0;
  for (const ExportItem& it : items) n += it.mesh->positions.size();
  return n;
}

bool pick_view(const scene::Frame& frame, int width, int height, ExportView* out, std::string* error) {
  if (frame.windows.empty() || frame.windows.front().views.empty()) {
    *error = "the scene has no window with a view to export";
    return false;
  }
  const scene::WindowFrame& w = frame.windows.front();
  const scene::View& v = w.views.front();
  ExportView e;
  const int win_w = width > 0 ? width : w.width_hint, win_h = height > 0 ? height : w.height_hint;
  // The viewport's pixels, as the renderer rounds them.
  auto px = [](float f, int n) { return std::clamp(static_cast<int>(std::lround(double(f) * n)), 0, n); };
  e.width = px(v.x + v.w, win_w) - px(v.x, win_w);
  e.height = px(v.y + v.h, win_h) - px(v.y, win_h);
  if (e.width <= 0 || e.height <= 0) {
    *error = "the first view of window " + w.id + " has no area to export";
    return false;
  }
  e.background = w.background;
  e.views_in_window = static_cast<int>(w.views.size());

  const scene::FrustumWindow fw = scene::fitted_window(v, float(e.width) / float(e.height));
  e.camera.perspective = v.perspective;
  e.camera.to_world = glm::inverse(glm::dmat4(v.view));
  // A rigid camera's axes are orthonormal only to float precision (the view matrix is
  // float): made exact, so that writers and readers that test them (POV-Ray) agree. A
  // scaled camera is left as the renderer draws it.
  glm::dvec3 cx(e.camera.to_world[0]), cy(e.camera.to_world[1]), cz(e.camera.to_world[2]);
  const double tol = 1e-5;
  if (std::abs(glm::dot(cx, cy)) < tol && std::abs(glm::dot(cx, cz)) < tol && std::abs(glm::dot(cy, cz)) < tol &&
      std::abs(glm::length(cx) - 1.0) < tol && std::abs(glm::length(cy) - 1.0) < tol &&
      std::abs(glm::length(cz) - 1.0) < tol && glm::dot(glm::cross(cx, cy), cz) > 0.0) {
    cz = glm::normalize(cz);
    cx = glm::normalize(cx - glm::dot(cx, cz) * cz);
    cy = glm::cross(cz, cx);
    e.camera.to_world[0] = glm::dvec4(cx, 0.0);
    e.camera.to_world[1] = glm::dvec4(cy, 0.0);
    e.camera.to_world[2] = glm::dvec4(cz, 0.0);
  }
  e.camera.left = fw.left;
  e.camera.right = fw.right;
  e.camera.bottom = fw.bottom;
  e.camera.top = fw.top;
  e.camera.znear = v.znear;
  e.camera.zfar = v.zfar;
  e.lights = v.lights;

  std::map<std::string, int> seen;  // node id -> how many items had it
  glm::dvec3 lo(1e300), hi(-1e300);
  auto unique_name = [&](const std::string& id) {
    const std::string base = id.empty() ? "item" : id;
    const int n = ++seen[base];
    return n == 1 ? base : base + "." + std::to_string(n);
  };
  auto grow = [&](const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (const scene::DrawItem& it : v.items) {
    if (it.lines && it.lod != scene::Lod::Off && it.lines->points.size() >= 2) {
      ExportCurve c;
      c.lines = it.lines;
      c.model = glm::dmat4(it.model);
      c.color = it.material.color;
      c.name = unique_name(it.node_id);
      for (const glm::vec3& p : c.lines->points) grow(glm::dvec3(c.model * glm::dvec4(glm::dvec3(p), 1.0)));
      e.curves.push_back(std::move(c));
      continue;
    }
    if (!it.mesh || it.lod == scene::Lod::Off || it.mesh->positions.empty()) continue;
    ExportItem x;
    x.mesh = it.mesh;
    x.model = glm::dmat4(it.model);
    x.smooth = (it.shading == scene::Shading::Gouraud || it.shading == scene::Shading::Phong) && x.has_normals();
    x.solid = it.solid && !it.unlit;
    x.parts = item_parts(it, frame, e.materials);
    if (x.parts.empty()) continue;
    x.name = unique_name(it.node_id);
    for (uint32_t k = 0; k < x.mesh->positions.size(); ++k) grow(world_position(x, k));
    e.items.push_back(std::move(x));
  }
  if (e.items.empty() && e.curves.empty()) {
    *error = "the first view of window " + w.id + " shows no surface or curve to export";
    return false;
  }
  e.bbox_min = lo;
  e.bbox_max = hi;
  *out = std::move(e);
  return true;
}

glm::dvec3 world_position(const ExportItem& it, uint32_t v) {
  return glm::dvec3(it.model * glm::dvec4(glm::dvec3(it.mesh->positions[v]), 1.0));
}

// Normals go by the inverse transpose, so a non-uniform scale keeps them normal.
glm::dmat3 normal_matrix(const ExportItem& it) { return glm::transpose(glm::inverse(glm::dmat3(it.model))); }

glm::dvec3 world_normal(const glm::dmat3& normal_matrix, const glm::vec3& normal) {
  const glm::dvec3 n = normal_matrix * glm::dvec3(normal);
  const double len = glm::length(n);
  return len > 0.0 ? n / len : glm::dvec3(0.0, 0.0, 1.0);
}

glm::dvec3 triangle_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double len = glm::length(n);
  return len > 0.0 ? n / len : glm::dvec3(0.0);
}

std::string num(double v) {
  float f = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
  if (f == 0.0f) f = 0.0f;  // no "-0"
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, f);
  return std::string(buf, r.ptr);
}

std::string num_exact(double v) {
  if (!std::isfinite(v) || v == 0.0) v = 0.0;
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace slv::exporter
