// The graphics-hardware Voronoi picture: a cone per vertex site and a "tent" (two
// planes sloping from the segment) per segment site, all at 45 degrees: a point at
// distance r from its site lies r below the face's plane (against its normal).
// Drawn with a depth test keeping the nearest (largest z), each pixel shows the colour
// of its nearest site.
#include <cmath>

#include <glm/geometric.hpp>

#include "algorithms/generalface/generalface.h"

namespace slv::algo {

ConeGeometry voronoi_cones(const SegmentVoronoi& vd, double R, int sides) {
  ConeGeometry g;
  sides = std::max(sides, 3);
  auto colour = [](uint32_t s) {
    // A fixed pseudo-random colour per site (golden-ratio hue walk).
    const float h = std::fmod(0.618034f * float(s), 1.0f) * 6.0f;
    const float x = 1.0f - std::abs(std::fmod(h, 2.0f) - 1.0f);
    glm::vec3 c = h < 1 ? glm::vec3(1, x, 0) : h < 2 ? glm::vec3(x, 1, 0) : h < 3 ? glm::vec3(0, 1, x)
                : h < 4 ? glm::vec3(0, x, 1) : h < 5 ? glm::vec3(x, 0, 1) : glm::vec3(1, 0, x);
    return 0.25f + 0.75f * c;
  };
  // Scene coordinates: the point of the face's plane, moved by z along its normal.
  const glm::dvec3 n = glm::normalize(glm::cross(vd.axis_u, vd.axis_v));
  auto vtx = [&](glm::dvec2 p, double z, glm::vec3 c) {
    g.positions.push_back(glm::vec3(vd.to3d(p) + z * n));
    g.colors.push_back(c);
    return static_cast<uint32_t>(g.positions.size() - 1);
  };
  for (uint32_t s = 0; s < vd.sites.size(); ++s) {
    const VoronoiSite& site = vd.sites[s];
    const glm::vec3 c = colour(s);
    if (!site.is_segment) {
      const uint32_t apex = vtx(site.a, 0, c);
      const uint32_t ring = static_cast<uint32_t>(g.positions.size());
      for (int i = 0; i < sides; ++i) {
        const double th = 2 * M_PI * i / sides;
        vtx(site.a + R * glm::dvec2(std::cos(th), std::sin(th)), -R, c);
      }
      for (int i = 0; i < sides; ++i) {
        g.triangles.insert(g.triangles.end(), {apex, ring + uint32_t(i), ring + uint32_t((i + 1) % sides)});
      }
    } else {
      const glm::dvec2 d = site.b - site.a;
      const double L = glm::length(d);
      if (!(L > 0)) continue;
      const glm::dvec2 n = R * glm::dvec2(-d.y, d.x) / L;
      const uint32_t a = vtx(site.a, 0, c), b = vtx(site.b, 0, c);
      const uint32_t al = vtx(site.a + n, -R, c), bl = vtx(site.b + n, -R, c);
      const uint32_t ar = vtx(site.a - n, -R, c), br = vtx(site.b - n, -R, c);
      g.triangles.insert(g.triangles.end(), {a, b, bl, a, bl, al, b, a, ar, b, ar, br});
    }
  }
  return g;
}

}  // namespace slv::algo
