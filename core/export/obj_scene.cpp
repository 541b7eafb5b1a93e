#include "export/obj_scene.h"

#include <glm/common.hpp>

namespace slv::exporter {

namespace {

std::string triple(const glm::dvec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

std::string mtl_text(const std::vector<scene::Material>& materials) {
  std::string o = "# slideview scene export: one material per surface\n";
  for (size_t i = 0; i < materials.size(); ++i) {
    const scene::Material& m = materials[i];
    const glm::dvec3 c(m.color);
    const glm::dvec3 spec = double(m.ks) * glm::mix(glm::dvec3(1.0), c, double(m.metallic));
    o += "\nnewmtl surface_" + std::to_string(i) + "\nKa " + triple(double(m.ka) * c) + "\nKd " +
         triple(double(m.kd) * c) + "\nKs " + triple(spec) + "\nNs " + num(m.exponent) + "\nd 1\nillum 2\n";
  }
  return o;
}

}  // namespace

ObjText write_obj_scene(const ExportView& v, const std::string& mtl_name) {
  ObjText t;
  std::string& o = t.obj;
  o = "# slideview scene export: " + std::to_string(v.items.size()) + " surface(s), " +
      std::to_string(v.vertex_count()) + " vertices, " + std::to_string(v.triangle_count()) +
      " triangles, in world coordinates\nmtllib " + mtl_name + "\n";
  // OBJ indices are global: each item's vertices follow the ones before.
  size_t base_v = 1, base_vt = 1, base_vn = 1;
  for (const ExportItem& it : v.items) {
    const draw::MeshBuffers& m = *it.mesh;
    o += "\no " + it.name + "\n";
    for (uint32_t k = 0; k < m.positions.size(); ++k) o += "v " + triple(world_position(it, k)) + "\n";
    const bool uv = it.has_texcoords(), vn = it.smooth;
    if (uv)
      for (const glm::vec2& c : m.texcoords) o += "vt " + num(c.x) + " " + num(c.y) + "\n";
    if (vn) {
      const glm::dmat3 nm = normal_matrix(it);
      for (const glm::vec3& n : m.normals) o += "vn " + triple(world_normal(nm, n)) + "\n";
    }
    const bool flip = it.mirrors();
    for (const ExportItem::Part& p : it.parts) {
      o += "usemtl surface_" + std::to_string(p.material) + "\n";
      for (size_t tri = p.first_triangle; tri < size_t(p.first_triangle) + p.triangle_count; ++tri) {
        o += "f";
        for (int k = 0; k < 3; ++k) {
          const uint32_t c = it.corner(tri, flip ? 2 - k : k);
          // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on " " + string here.
          o += ' ';
          o += std::to_string(base_v + c);
          if (uv || vn) o += '/';
          if (uv) o += std::to_string(base_vt + c);
          if (vn) {
            o += '/';
            o += std::to_string(base_vn + c);
          }
        }
        o += "\n";
      }
    }
    base_v += m.positions.size();
    if (uv) base_vt += m.texcoords.size();
    if (vn) base_vn += m.normals.size();
  }
  // Curves: `l` elements over their points, in a material of their colour.
  for (size_t i = 0; i < v.curves.size(); ++i) {
    const ExportCurve& c = v.curves[i];
    o += "\no " + c.name + "\nusemtl curve_" + std::to_string(i) + "\n";
    const size_t n = 2 * c.segment_count();
    for (size_t k = 0; k < n; ++k)
      o += "v " + triple(glm::dvec3(c.model * glm::dvec4(glm::dvec3(c.lines->points[k]), 1.0))) + "\n";
    for (size_t k = 0; k < n; k += 2) {
      o += "l ";
      o += std::to_string(base_v + k);
      o += ' ';
      o += std::to_string(base_v + k + 1);
      o += '\n';
    }
    base_v += n;
  }
  t.mtl = mtl_text(v.materials);
  for (size_t i = 0; i < v.curves.size(); ++i)  // lit by nothing: the colour as it is
    t.mtl += "\nnewmtl curve_" + std::to_string(i) + "\nKa 0 0 0\nKd " + triple(glm::dvec3(v.curves[i].color)) +
             "\nKs 0 0 0\nd 1\nillum 0\n";
  return t;
}

}  // namespace slv::exporter
