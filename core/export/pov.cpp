#include "export/pov.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace slv::exporter {

namespace {

std::string vec(const glm::dvec3& v) { return "<" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ">"; }
std::string vec_exact(const glm::dvec3& v) {
  return "<" + num_exact(v.x) + ", " + num_exact(v.y) + ", " + num_exact(v.z) + ">";
}
std::string rgb(const glm::vec3& c) { return "rgb " + vec(glm::dvec3(c)); }

std::string camera_text(const ExportCamera& c) {
  const glm::dvec3 x = c.axis(0), y = c.axis(1), z = c.axis(2);
  const double cx = 0.5 * (c.left + c.right), cy = 0.5 * (c.bottom + c.top);
  std::string o = "camera {\n";
  if (c.perspective) {
    // A ray through the picture's (u, v) in [-1/2, 1/2]^2 goes along direction + u right
    // + v up: the window on the plane at distance 1, centred where the frustum is (an
    // off-centre frustum's direction is not perpendicular to right and up: POV-Ray
    // warns, and renders it as meant).
    o += "  perspective\n  location " + vec_exact(c.eye()) + "\n";
    o += "  direction " + vec_exact(-z + cx * x + cy * y) + "\n";
  } else {
    // Parallel rays start on the plane of `location`: moved back when the near plane
    // lies behind the eye (a parallel camera may straddle it).
    const double back = std::max(0.0, -c.znear);
    o += "  orthographic\n  location " + vec_exact(c.eye() + cx * x + cy * y + back * z) + "\n";
    o += "  direction " + vec_exact(-z) + "\n";
  }
  o += "  right " + vec_exact((c.right - c.left) * x) + "\n  up " + vec_exact((c.top - c.bottom) * y) + "\n}\n";
  return o;
}

std::string lights_text(const ExportView& v) {
  glm::vec3 ambient(0.0f);
  const glm::dvec3 centre = 0.5 * (v.bbox_min + v.bbox_max);
  const double far = 10.0 * std::max(glm::length(v.bbox_max - v.bbox_min), 1.0);
  std::string o;
  for (const scene::Light& l : v.lights) {
    const glm::dvec3 dir = glm::length(l.direction) > 0.0f ? glm::normalize(glm::dvec3(l.direction))
                                                           : glm::dvec3(0.0, 0.0, -1.0);
    switch (l.type) {
      case scene::LightType::Ambient:
        ambient += l.color;
        break;
      case scene::LightType::Directional:
        o += "light_source { " + vec(centre - far * dir) + " color " + rgb(l.color) + " parallel point_at " +
             vec(centre) + " }\n";
        break;
      case scene::LightType::Point:
      case scene::LightType::Spot: {
        o += "light_source { " + vec(glm::dvec3(l.position)) + " color " + rgb(l.color);
        if (l.type == scene::LightType::Spot) {
          const double a = std::clamp(double(l.angle_deg), 0.0, 90.0);
          o += "\n  spotlight point_at " + vec(glm::dvec3(l.position) + dir) + " radius " + num(a) + " falloff " +
               num(a) + " tightness " + num(std::clamp(double(l.angularfalloff), 0.0, 100.0));
        }
        if (l.falloff > 0.0f && l.deaddistance > 0.0f)
          o += "\n  fade_distance " + num(l.deaddistance) + " fade_power " + num(l.falloff);
        o += " }\n";
        break;
      }
    }
  }
  return "global_settings { assumed_gamma 1 ambient_light " + rgb(ambient) + " }\n\n" + o;
}

std::string material_text(const scene::Material& m, size_t i) {
  // POV-Ray's roughness is the reciprocal of the Blinn exponent; it accepts (0, 1].
  const double roughness = std::clamp(1.0 / std::max(double(m.exponent), 1e-6), 5e-4, 1.0);
  return "#declare slv_surface_" + std::to_string(i) + " = texture {\n  pigment { " + rgb(m.color) +
         " }\n  finish { ambient " + num(m.ka) + " diffuse " + num(m.kd) + " specular " + num(m.ks) +
         " roughness " + num(roughness) + " metallic " + num(std::clamp(double(m.metallic), 0.0, 1.0)) +
         " }\n}\n";
}

std::string mesh_text(const ExportItem& it) {
  const draw::MeshBuffers& m = *it.mesh;
  std::string o = "// " + it.name + "\nmesh2 {\n  vertex_vectors { " + std::to_string(m.positions.size());
  for (const glm::vec3& p : m.positions) o += ",\n    " + vec(glm::dvec3(p));
  o += "\n  }\n";
  if (it.smooth) {  // as many normals as vertices: indexed by face_indices
    o += "  normal_vectors { " + std::to_string(m.normals.size());
    for (const glm::vec3& n : m.normals) o += ",\n    " + vec(glm::dvec3(n));
    o += "\n  }\n";
  }
  bool one_material = true;
  for (const ExportItem::Part& p : it.parts) one_material = one_material && p.material == it.parts[0].material;
  // Several surfaces: a texture list, each face naming its own.
  std::vector<int> used;
  if (!one_material) {
    for (const ExportItem::Part& p : it.parts)
      if (std::find(used.begin(), used.end(), p.material) == used.end()) used.push_back(p.material);
    o += "  texture_list { " + std::to_string(used.size());
    for (int k : used) o += ", texture { slv_surface_" + std::to_string(k) + " }";
    o += " }\n";
  }
  o += "  face_indices { " + std::to_string(it.triangle_count());
  for (const ExportItem::Part& p : it.parts) {
    const std::string tex =
        one_material ? "" : ", " + std::to_string(std::find(used.begin(), used.end(), p.material) - used.begin());
    for (size_t t = p.first_triangle; t < size_t(p.first_triangle) + p.triangle_count; ++t)
      o += ",\n    <" + std::to_string(it.corner(t, 0)) + ", " + std::to_string(it.corner(t, 1)) + ", " +
           std::to_string(it.corner(t, 2)) + ">" + tex;
  }
  o += "\n  }\n";
  if (one_material) o += "  texture { slv_surface_" + std::to_string(it.parts[0].material) + " }\n";
  // POV-Ray's matrix: x' = v00 x + v10 y + v20 z + v30, i.e. glm's columns in order.
  o += "  matrix <";
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) o += num(it.model[c][r]) + (c == 3 && r == 2 ? "" : ", ");
  o += ">\n}\n\n";
  return o;
}

}  // namespace

std::string write_pov(const ExportView& v, const std::string& title) {
  std::string o = "// " + title + ", exported by slideview: " + std::to_string(v.items.size()) + " surface(s), " +
                  std::to_string(v.triangle_count()) + " triangles\n// render: povray +W" +
                  std::to_string(v.width) + " +H" + std::to_string(v.height) +
                  " File_Gamma=1 FILE.pov\n// (the colours are the viewer's, which shades without gamma: with POV-Ray's "
                  "default sRGB file gamma the picture comes out lighter)\n#version 3.7;\n\n";
  o += lights_text(v);
  o += "background { " + rgb(v.background) + " }\n\n" + camera_text(v.camera) + "\n";
  for (size_t i = 0; i < v.materials.size(); ++i) o += material_text(v.materials[i], i);
  o += "\n";
  for (const ExportItem& it : v.items) o += mesh_text(it);
  return o;
}

}  // namespace slv::exporter
