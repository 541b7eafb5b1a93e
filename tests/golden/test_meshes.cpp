#include "test_meshes.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace slv::golden {

namespace {
void finish(scene::MeshBuffers& m, uint64_t id) {
  m.id = id;
  m.topology_version = 1;
  m.geometry_version = 1;
  m.bbox_min = m.bbox_max = m.positions.empty() ? glm::vec3(0.0f) : m.positions[0];
  for (const glm::vec3& p : m.positions) {
    m.bbox_min = glm::min(m.bbox_min, p);
    m.bbox_max = glm::max(m.bbox_max, p);
  }
}
}  // namespace

scene::MeshBuffers make_cube(uint64_t id) {
  scene::MeshBuffers m;
  const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const glm::vec3 nn = n[f];
    // u x v = n, so corners listed counter-clockwise in (u, v) face outwards.
    const glm::vec3 helper = std::abs(nn.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 u = glm::cross(helper, nn);
    const glm::vec3 v = glm::cross(nn, u);
    uint32_t base = static_cast<uint32_t>(m.positions.size());
    const float s[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (auto& c : s) {
      m.positions.push_back(0.5f * (nn + c[0] * u + c[1] * v));
      m.normals.push_back(nn);
    }
    m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  // The 12 polygon edges once each: the 4 edges of the +z and -z faces and 4 verticals.
  auto idx = [&](const glm::vec3& p) {
    for (uint32_t i = 0; i < m.positions.size(); ++i)
      if (glm::length(m.positions[i] - p) < 1e-6f) return i;
    return 0u;
  };
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(i & bit)) {
        auto corner = [](int k) {
          return glm::vec3(k & 1 ? 0.5f : -0.5f, k & 2 ? 0.5f : -0.5f, k & 4 ? 0.5f : -0.5f);
        };
        m.edges.push_back(idx(corner(i)));
        m.edges.push_back(idx(corner(i | bit)));
      }
  finish(m, id);
  return m;
}

scene::MeshBuffers make_sphere(uint64_t id, float r, int stacks, int slices) {
  scene::MeshBuffers m;
  for (int i = 0; i <= stacks; ++i) {
    float th = static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(stacks);
    for (int j = 0; j <= slices; ++j) {
      float ph = 2.0f * static_cast<float>(M_PI) * static_cast<float>(j) / static_cast<float>(slices);
      glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph));
      m.positions.push_back(r * n);
      m.normals.push_back(n);
    }
  }
  auto at = [&](int i, int j) { return static_cast<uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
      m.edges.insert(m.edges.end(), {a, b, a, d});
    }
  finish(m, id);
  return m;
}

scene::MeshBuffers make_quad(uint64_t id, float size) {
  scene::MeshBuffers m;
  float h = 0.5f * size;
  m.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.triangles = {0, 1, 2, 0, 2, 3};
  m.edges = {0, 1, 1, 2, 2, 3, 3, 0};
  finish(m, id);
  return m;
}

scene::View look_at_view(const glm::vec3& eye, const glm::vec3& target, float half, bool perspective) {
  scene::View v;
  v.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  v.eye = eye;
  v.perspective = perspective;
  v.left = v.bottom = -half;
  v.right = v.top = half;
  v.znear = perspective ? 0.1f : -100.0f;
  v.zfar = 100.0f;
  return v;
}

scene::Light ambient(float level) {
  scene::Light l;
  l.type = scene::LightType::Ambient;
  l.color = glm::vec3(level);
  return l;
}

scene::Light directional(const glm::vec3& dir, const glm::vec3& color) {
  scene::Light l;
  l.type = scene::LightType::Directional;
  l.direction = dir;
  l.color = color;
  return l;
}

scene::Light point_light(const glm::vec3& pos, float deaddistance, float falloff) {
  scene::Light l;
  l.type = scene::LightType::Point;
  l.position = pos;
  l.deaddistance = deaddistance;
  l.falloff = falloff;
  return l;
}

scene::Light spot_light(const glm::vec3& pos, const glm::vec3& dir, float angle_deg,
                        float angularfalloff) {
  scene::Light l;
  l.type = scene::LightType::Spot;
  l.position = pos;
  l.direction = dir;
  l.angle_deg = angle_deg;
  l.angularfalloff = angularfalloff;
  return l;
}

}  // namespace slv::golden
