#include "export/gltf.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "io/png_write.h"
#include "scene/transform.h"

namespace slv::exporter {

namespace {

constexpr uint32_t kMagic = 0x46546C67;     // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126, kUint = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else o += c;
  }
  return o + "\"";
}

std::string list(const std::vector<std::string>& items) {
  std::string o = "[";
  for (size_t i = 0; i < items.size(); ++i) o += (i ? "," : "") + items[i];
  return o + "]";
}

std::string floats(std::initializer_list<double> v) {
  std::vector<std::string> s;
  for (double d : v) s.push_back(num(d));
  return list(s);
}

// The BIN chunk and the JSON arrays that describe it.
class Builder {
 public:
  // A buffer view of raw data with one accessor over it; returns the accessor index.
  int accessor(const void* data, size_t bytes, int component, size_t count, const char* type, int target,
               const std::string& extra = "") {
    const size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    if (bytes) std::memcpy(bin_.data() + offset, data, bytes);
    while (bin_.size() % 4) bin_.push_back(0);  // every view starts 4-byte aligned
    views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" +
                     std::to_string(bytes) + ",\"target\":" + std::to_string(target) + "}");
    accessors_.push_back("{\"bufferView\":" + std::to_string(views_.size() - 1) + ",\"componentType\":" +
                         std::to_string(component) + ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type +
                         "\"" + extra + "}");
    return static_cast<int>(accessors_.size() - 1);
  }
  // A buffer view of raw bytes (an embedded image); returns the view's index.
  int raw_view(const std::string& bytes) {
    const size_t offset = bin_.size();
    bin_.insert(bin_.end(), bytes.begin(), bytes.end());
    while (bin_.size() % 4) bin_.push_back(0);
    views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" +
                     std::to_string(bytes.size()) + "}");
    return static_cast<int>(views_.size() - 1);
  }
  std::vector<uint8_t>& bin() { return bin_; }
  const std::vector<std::string>& views() const { return views_; }
  const std::vector<std::string>& accessors() const { return accessors_; }

 private:
  std::vector<uint8_t> bin_;
  std::vector<std::string> views_, accessors_;
};

// texture: the glTF texture of the surface's bitmap, -1 for none. A texture map replaces
// the surface's colour (as in the viewer), so the factor is then white.
std::string material_json(const scene::Material& m, bool double_sided, int texture, size_t i) {
  const double roughness = m.ks > 0.0f ? std::pow(2.0 / (std::max(double(m.exponent), 0.0) + 2.0), 0.25) : 1.0;
  const std::string color = texture >= 0 ? floats({1, 1, 1, 1}) : floats({m.color.r, m.color.g, m.color.b, 1.0});
  return "{\"name\":\"surface_" + std::to_string(i) + "\",\"pbrMetallicRoughness\":{\"baseColorFactor\":" + color +
         (texture >= 0 ? ",\"baseColorTexture\":{\"index\":" + std::to_string(texture) + ",\"texCoord\":0}" : "") +
         ",\"metallicFactor\":" + num(std::clamp(double(m.metallic), 0.0, 1.0)) +
         ",\"roughnessFactor\":" + num(std::clamp(roughness, 0.0, 1.0)) + "}" +
         (double_sided ? ",\"doubleSided\":true" : "") + "}";
}

std::string matrix_json(const glm::dmat4& m) {
  std::vector<std::string> s;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) s.push_back(num(m[c][r]));
  return list(s);
}

std::string camera_json(const ExportCamera& c) {
  const double w = c.right - c.left, h = c.top - c.bottom;
  if (!c.perspective)
    return "{\"type\":\"orthographic\",\"orthographic\":{\"xmag\":" + num(0.5 * w) + ",\"ymag\":" + num(0.5 * h) +
           ",\"znear\":" + num(std::max(0.0, c.znear)) + ",\"zfar\":" + num(std::max(c.zfar, std::max(0.0, c.znear) + 1e-3)) + "}}";
  const double znear = c.znear > 0.0 ? c.znear : 1e-4;
  return "{\"type\":\"perspective\",\"perspective\":{\"aspectRatio\":" + num(w / h) + ",\"yfov\":" +
         num(2.0 * std::atan(0.5 * h)) + ",\"znear\":" + num(znear) + ",\"zfar\":" + num(std::max(c.zfar, znear * 2.0)) +
         "}}";
}

}  // namespace

std::string write_glb(const ExportView& v) {
  Builder b;
  std::vector<std::string> meshes, nodes, materials, lights;
  std::vector<std::string> children;
  // Items drawing the same buffers the same way share a glTF mesh.
  std::map<std::tuple<const draw::MeshBuffers*, bool, bool, std::vector<int>>, int> mesh_of;
  // (surface, double sided, textured) -> glTF material
  std::map<std::tuple<int, bool, bool>, int> material_of;
  // Texture maps: one PNG image and texture per bitmap (environment maps have no glTF
  // form: those surfaces keep their colour).
  std::map<const io::Image*, int> texture_of;
  std::vector<std::string> images, textures;
  auto texture_index = [&](const scene::Material& m) {
    if (!m.texture || m.texture_mode != scene::TextureMode::Map) return -1;
    auto t = texture_of.find(m.texture.get());
    if (t != texture_of.end()) return t->second;
    const std::string png = io::encode_png(*m.texture);
    int index = -1;
    if (!png.empty()) {
      images.push_back("{\"bufferView\":" + std::to_string(b.raw_view(png)) + ",\"mimeType\":\"image/png\"}");
      index = static_cast<int>(textures.size());
      textures.push_back("{\"sampler\":0,\"source\":" + std::to_string(images.size() - 1) + "}");
    }
    texture_of.emplace(m.texture.get(), index);
    return index;
  };
  for (const ExportItem& it : v.items) {
    std::vector<int> mats;
    for (const ExportItem::Part& p : it.parts) mats.push_back(p.material);
    const auto key = std::make_tuple(it.mesh, it.smooth, it.solid, mats);
    auto found = mesh_of.find(key);
    int mesh_index;
    if (found != mesh_of.end()) {
      mesh_index = found->second;
    } else {
      const draw::MeshBuffers& m = *it.mesh;
      glm::vec3 lo(m.positions[0]), hi(m.positions[0]);
      for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
      std::string attrs = "\"POSITION\":" + std::to_string(b.accessor(
          m.positions.data(), m.positions.size() * sizeof(glm::vec3), kFloat, m.positions.size(), "VEC3", kArrayBuffer,
          ",\"min\":" + floats({lo.x, lo.y, lo.z}) + ",\"max\":" + floats({hi.x, hi.y, hi.z})));
      if (it.smooth)
        attrs += ",\"NORMAL\":" + std::to_string(b.accessor(m.normals.data(), m.normals.size() * sizeof(glm::vec3),
                                                            kFloat, m.normals.size(), "VEC3", kArrayBuffer));
      if (it.has_texcoords()) {
        std::vector<glm::vec2> uv(m.texcoords.size());
        for (size_t k = 0; k < uv.size(); ++k) uv[k] = {m.texcoords[k].x, 1.0f - m.texcoords[k].y};
        attrs += ",\"TEXCOORD_0\":" + std::to_string(b.accessor(uv.data(), uv.size() * sizeof(glm::vec2), kFloat,
                                                                uv.size(), "VEC2", kArrayBuffer));
      }
      std::vector<std::string> prims;
      for (const ExportItem::Part& p : it.parts) {
        const scene::Material& sm = v.materials[static_cast<size_t>(p.material)];
        const int tex = it.has_texcoords() ? texture_index(sm) : -1;
        auto mk = std::make_tuple(p.material, !it.solid, tex >= 0);
        auto mf = material_of.find(mk);
        if (mf == material_of.end()) {
          mf = material_of.emplace(mk, static_cast<int>(materials.size())).first;
          materials.push_back(material_json(sm, !it.solid, tex, static_cast<size_t>(p.material)));
        }
        const int idx = b.accessor(m.triangles.data() + 3 * size_t(p.first_triangle),
                                   3 * size_t(p.triangle_count) * sizeof(uint32_t), kUint, 3 * size_t(p.triangle_count),
                                   "SCALAR", kElementArrayBuffer);
        prims.push_back("{\"attributes\":{" + attrs + "},\"indices\":" + std::to_string(idx) +
                        ",\"material\":" + std::to_string(mf->second) + ",\"mode\":4}");
      }
      mesh_index = static_cast<int>(meshes.size());
      meshes.push_back("{\"name\":" + json_string(it.name) + ",\"primitives\":" + list(prims) + "}");
      mesh_of.emplace(key, mesh_index);
    }
    children.push_back(std::to_string(nodes.size() + 1));
    nodes.push_back("{\"name\":" + json_string(it.name) + ",\"matrix\":" + matrix_json(it.model) +
                    ",\"mesh\":" + std::to_string(mesh_index) + "}");
  }
  // Curves: LINES primitives (segment pairs, no indices) in an unlit material of their
  // colour (KHR_materials_unlit), as the viewer draws them.
  bool unlit_used = false;
  for (const ExportCurve& c : v.curves) {
    const std::vector<glm::vec3>& pts = c.lines->points;
    const size_t n = 2 * c.segment_count();
    glm::vec3 lo(pts[0]), hi(pts[0]);
    for (size_t k = 0; k < n; ++k) lo = glm::min(lo, pts[k]), hi = glm::max(hi, pts[k]);
    const int acc = b.accessor(pts.data(), n * sizeof(glm::vec3), kFloat, n, "VEC3", kArrayBuffer,
                               ",\"min\":" + floats({lo.x, lo.y, lo.z}) + ",\"max\":" + floats({hi.x, hi.y, hi.z}));
    materials.push_back("{\"name\":" + json_string(c.name) + ",\"pbrMetallicRoughness\":{\"baseColorFactor\":" +
                        floats({c.color.r, c.color.g, c.color.b, 1.0}) +
                        ",\"metallicFactor\":0,\"roughnessFactor\":1},\"extensions\":{\"KHR_materials_unlit\":{}}}");
    unlit_used = true;
    meshes.push_back("{\"name\":" + json_string(c.name) + ",\"primitives\":[{\"attributes\":{\"POSITION\":" +
                     std::to_string(acc) + "},\"material\":" + std::to_string(materials.size() - 1) + ",\"mode\":1}]}");
    children.push_back(std::to_string(nodes.size() + 1));
    nodes.push_back("{\"name\":" + json_string(c.name) + ",\"matrix\":" + matrix_json(c.model) +
                    ",\"mesh\":" + std::to_string(meshes.size() - 1) + "}");
  }
  children.push_back(std::to_string(nodes.size() + 1));
  nodes.push_back("{\"name\":\"camera\",\"matrix\":" + matrix_json(v.camera.to_world) + ",\"camera\":0}");
  for (const scene::Light& l : v.lights) {
    if (l.type == scene::LightType::Ambient) continue;
    const glm::dvec3 dir = glm::length(l.direction) > 0.0f ? glm::dvec3(l.direction) : glm::dvec3(0, 0, -1);
    std::string j = "{\"color\":" + floats({l.color.r, l.color.g, l.color.b}) + ",\"intensity\":1,\"type\":";
    if (l.type == scene::LightType::Directional) j += "\"directional\"";
    else if (l.type == scene::LightType::Point) j += "\"point\"";
    else
      j += "\"spot\",\"spot\":{\"innerConeAngle\":0,\"outerConeAngle\":" +
           num(glm::radians(std::clamp(double(l.angle_deg), 1e-3, 90.0))) + "}";
    j += "}";
    const glm::dvec3 at = l.type == scene::LightType::Directional ? 0.5 * (v.bbox_min + v.bbox_max)
                                                                   : glm::dvec3(l.position);
    // A glTF light shines down its node's -z: the node looks along the light.
    const glm::dmat4 pose = scene::lookat_matrix(at, at + dir, glm::dvec3(0, 1, 0));
    children.push_back(std::to_string(nodes.size() + 1));
    nodes.push_back("{\"name\":\"light_" + std::to_string(lights.size()) + "\",\"matrix\":" + matrix_json(pose) + ",\"extensions\":{\"KHR_lights_punctual\":{\"light\":" +
                    std::to_string(lights.size()) + "}}}");
    lights.push_back(j);
  }
  nodes.insert(nodes.begin(), "{\"name\":\"slideview\",\"children\":" + list(children) + "}");

  std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"slideview\"}";
  std::vector<std::string> used;
  if (!lights.empty()) used.push_back("\"KHR_lights_punctual\"");
  if (unlit_used) used.push_back("\"KHR_materials_unlit\"");
  if (!used.empty()) json += ",\"extensionsUsed\":" + list(used);
  if (!lights.empty())
    json += ",\"extensions\":{\"KHR_lights_punctual\":{\"lights\":" + list(lights) + "}}";
  json += ",\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":" + list(nodes) + ",\"meshes\":" + list(meshes) +
          ",\"materials\":" + list(materials) + ",\"cameras\":[" + camera_json(v.camera) + "]";
  if (!textures.empty())  // linear filtering with mipmaps, repeating as the viewer's
    json += ",\"samplers\":[{\"magFilter\":9729,\"minFilter\":9987,\"wrapS\":10497,\"wrapT\":10497}]"
            ",\"images\":" + list(images) + ",\"textures\":" + list(textures);
  json += ",\"accessors\":" + list(b.accessors()) + ",\"bufferViews\":" + list(b.views()) +
          ",\"buffers\":[{\"byteLength\":" + std::to_string(b.bin().size()) + "}]}";
  while (json.size() % 4) json += ' ';  // the JSON chunk is padded with spaces

  const std::vector<uint8_t>& bin = b.bin();  // already a multiple of 4
  const uint32_t total = 12 + 8 + static_cast<uint32_t>(json.size()) + 8 + static_cast<uint32_t>(bin.size());
  std::string out;
  out.reserve(total);
  auto u32 = [&](uint32_t x) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((x >> (8 * i)) & 0xFF);  // little-endian
  };
  u32(kMagic);
  u32(2);
  u32(total);
  u32(static_cast<uint32_t>(json.size()));
  u32(kChunkJson);
  out += json;
  u32(static_cast<uint32_t>(bin.size()));
  u32(kChunkBin);
  out.append(reinterpret_cast<const char*>(bin.data()), bin.size());
  return out;
}

}  // namespace slv::exporter
