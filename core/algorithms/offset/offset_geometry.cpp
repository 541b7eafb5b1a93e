#include "algorithms/offset/offset_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "util/parallel.h"

namespace slv::algo::offset_detail {

using glm::dvec2;
using glm::dvec3;

namespace {

dvec3 newell_normal(const std::vector<dvec3>& pos, const InputTopology& t, size_t f) {
  dvec3 n(0.0);
  const uint32_t s = t.facet_start[f], e = t.facet_start[f + 1];
  for (uint32_t i = s; i < e; ++i) {
    const dvec3& a = pos[t.facet_vertex[i]];
    const dvec3& b = pos[t.facet_vertex[i + 1 < e ? i + 1 : s]];
    n += glm::cross(a, b);
  }
  return n;
}

dvec3 safe_normalize(const dvec3& v) {
  const double l = glm::length(v);
  return l > 0 ? v / l : dvec3(0.0);
}

double cross2(const dvec2& a, const dvec2& b) { return a.x * b.y - a.y * b.x; }

// Proper or touching intersection of segments ab and cd (doubles; used only to reject
// inset polygons, where a near-miss counts as a miss).
bool segments_cross(const dvec2& a, const dvec2& b, const dvec2& c, const dvec2& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 &&
         d3 != 0 && d4 != 0;
}

bool inside_polygon(const std::vector<dvec2>& poly, const dvec2& p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const dvec2 &a = poly[i], &b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) &&
        p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      in = !in;
  }
  return in;
}

}  // namespace

void vertex_normals(const std::vector<dvec3>& pos, const InputTopology& t,
                    std::vector<dvec3>& normal, std::vector<dvec3>& second_sum) {
  // Each corner adds its normal weighted by its angle, atan2(|a x b|, a . b): accurate
  // for every angle (the offset's geometry depends on it, unlike shading normals).
  auto add_facets = [&](std::vector<dvec3>& sum, size_t f0, size_t f1) {
    for (size_t f = f0; f < f1; ++f) {
      const uint32_t s = t.facet_start[f], e = t.facet_start[f + 1];
      for (uint32_t i = s; i < e; ++i) {
        const qe::Index v = t.facet_vertex[i];
        const dvec3& p = pos[v];
        const dvec3 a = pos[t.facet_vertex[i + 1 < e ? i + 1 : s]] - p;  // to next
        const dvec3 b = pos[t.facet_vertex[i > s ? i - 1 : e - 1]] - p;  // to previous
        const dvec3 c = glm::cross(a, b);
        const double len = glm::length(c);
        if (len > 0) sum[v] += c * (std::atan2(len, glm::dot(a, b)) / len);
      }
    }
  };
  util::parallel_sum(t.facet_count(), kParallelItems, t.vertex_count, normal, second_sum, add_facets);
  // Vertices whose corner normals cancel (or are all degenerate): area-weighted instead.
  std::vector<qe::Index> bad;
  for (qe::Index v = 0; v < t.vertex_count; ++v) {
    const double l = glm::length(normal[v]);
    if (l > 1e-12) normal[v] /= l;
    else if (t.vertex_used[v]) bad.push_back(v);
  }
  if (bad.empty()) return;
  std::vector<dvec3> area(t.vertex_count, dvec3(0.0));
  for (size_t f = 0; f < t.facet_count(); ++f) {
    const dvec3 n = newell_normal(pos, t, f);
    for (uint32_t i = t.facet_start[f]; i < t.facet_start[f + 1]; ++i)
      area[t.facet_vertex[i]] += n;
  }
  for (qe::Index v : bad) {
    const double l = glm::length(area[v]);
    normal[v] = l > 0 ? area[v] / l : dvec3(0, 0, 1);
  }
}

void rim_mitres(const std::vector<dvec3>& pos, const InputTopology& t,
                const std::vector<dvec3>& normal, std::vector<dvec3>& mitre) {
  mitre.assign(t.loop_vertex.size(), dvec3(0.0));
  for (size_t l = 0; l < t.loop_count(); ++l) {
    const uint32_t s = t.loop_start[l], e = t.loop_start[l + 1];
    for (uint32_t i = s; i < e; ++i) {
      const qe::Index u = t.loop_vertex[i > s ? i - 1 : e - 1];
      const qe::Index v = t.loop_vertex[i];
      const qe::Index w = t.loop_vertex[i + 1 < e ? i + 1 : s];
      const dvec3& n = normal[v];
      const dvec3 d1 = pos[v] - pos[u], d2 = pos[w] - pos[v];
      // The facets lie to the left of the loop (counter-clockwise about n), so the
      // outward perpendicular of edge d in the tangent plane is d x n.
      dvec3 o1 = safe_normalize(glm::cross(d1, n));
      dvec3 o2 = safe_normalize(glm::cross(d2, n));
      if (o1 == dvec3(0.0)) o1 = o2;
      if (o2 == dvec3(0.0)) o2 = o1;
      const dvec3 sum = o1 + o2;
      const double slen = glm::length(sum);
      if (slen < 1e-9) {  // the loop turns back on itself: continue straight on
        mitre[i] = safe_normalize(glm::length(d1) > 0 ? d1 : d2) * kMitreLimit;
        continue;
      }
      dvec3 m = sum / (1.0 + glm::dot(o1, o2));
      if (glm::length(m) > kMitreLimit) m = sum / slen * kMitreLimit;
      mitre[i] = m;
    }
  }
}

void inset_mitres(const std::vector<dvec3>& pos, const InputTopology& t,
                  std::vector<dvec3>& mitre, std::vector<uint8_t>& ok,
                  std::vector<dvec3>& facet_normal) {
  mitre.resize(t.facet_vertex.size());  // every element is written below
  ok.resize(t.facet_vertex.size());
  facet_normal.resize(t.facet_count());
  // Facets are independent: each writes only its own corners and normal.
  util::parallel_halves(t.facet_count(), kParallelItems, [&](size_t f0, size_t f1) {
    for (size_t f = f0; f < f1; ++f) {
      const dvec3 n = safe_normalize(newell_normal(pos, t, f));
      facet_normal[f] = n;
      const uint32_t s = t.facet_start[f], e = t.facet_start[f + 1];
      // Inward perpendicular of each edge (left of it, counter-clockwise about n: n x d),
      // computed once per edge and shared by the edge's two corners.
      auto inward = [&](uint32_t i) {  // of the edge from corner i to the next
        const dvec3 d = pos[t.facet_vertex[i + 1 < e ? i + 1 : s]] - pos[t.facet_vertex[i]];
        return safe_normalize(glm::cross(n, d));
      };
      dvec3 in1 = inward(e - 1);
      for (uint32_t i = s; i < e; ++i) {
        const dvec3 in2 = inward(i);
        mitre[i] = dvec3(0.0);
        ok[i] = 0;
        const double c = 1.0 + glm::dot(in1, in2);
        if (n != dvec3(0.0) && in1 != dvec3(0.0) && in2 != dvec3(0.0) && c >= 1e-9) {
          mitre[i] = (in1 + in2) / c;
          ok[i] = 1;
        }
        in1 = in2;
      }
    }
  });
}

bool hole_fits(const std::vector<dvec3>& pos, const InputTopology& t, size_t f,
               const std::vector<dvec3>& mitre, const std::vector<uint8_t>& ok,
               const std::vector<dvec3>& facet_normal, double width,
               HoleScratch& scratch) {
  if (!(width > 0)) return false;
  const uint32_t s = t.facet_start[f], e = t.facet_start[f + 1];
  const size_t k = e - s;
  const dvec3 n = facet_normal[f];
  if (n == dvec3(0.0)) return false;
  for (uint32_t i = s; i < e; ++i)
    if (!ok[i]) return false;
  // Fast path, in 3D: the same tests as the 2D ones below (projecting onto the facet's
  // plane only removes the component along n, and the mitres have none).
  {
    const dvec3& origin = pos[t.facet_vertex[s]];
    double diameter2 = 0;  // squared: one square root per facet, not one per corner
    for (uint32_t i = s + 1; i < e; ++i) {
      const dvec3 d = pos[t.facet_vertex[i]] - origin;
      diameter2 = std::max(diameter2, glm::dot(d, d));
    }
    const double tol = 1e-9 * std::sqrt(diameter2);
    bool convex = true;
    double area = 0;
    for (uint32_t i = s; i < e; ++i) {
      const uint32_t j = i + 1 < e ? i + 1 : s, h = i > s ? i - 1 : e - 1;
      const dvec3& pi = pos[t.facet_vertex[i]];
      const dvec3 od = pos[t.facet_vertex[j]] - pi;
      const dvec3 id = od + width * (mitre[j] - mitre[i]);
      const double on = glm::dot(od, n);
      const double id_len2 = glm::dot(id, id) - on * on;
      if (glm::dot(od, id) - on * on <= 0 || id_len2 <= tol * tol) return false;  // flipped
      if (glm::dot(n, glm::cross(pi - pos[t.facet_vertex[h]], od)) <= 0) convex = false;
      const dvec3 qi = pi - origin + width * mitre[i];
      const dvec3 qj = pos[t.facet_vertex[j]] - origin + width * mitre[j];
      area += glm::dot(n, glm::cross(qi, qj));
    }
    if (area <= 0) return false;
    if (convex) return true;  // a convex facet's mitred inset is valid when no edge flips
  }
  // Non-convex: in the facet's plane, with an orthonormal basis counter-clockwise about n.
  const dvec3 helper = std::abs(n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  const dvec3 e1 = glm::normalize(glm::cross(helper, n));
  const dvec3 e2 = glm::cross(n, e1);
  const dvec3 origin = pos[t.facet_vertex[s]];
  std::vector<dvec2>& outer = scratch.outer;
  std::vector<dvec2>& inner = scratch.inner;
  outer.resize(k);
  inner.resize(k);
  for (size_t i = 0; i < k; ++i) {
    const dvec3 p = pos[t.facet_vertex[s + i]] - origin;
    const dvec3 q = p + width * mitre[s + i];
    outer[i] = dvec2(glm::dot(p, e1), glm::dot(p, e2));
    inner[i] = dvec2(glm::dot(q, e1), glm::dot(q, e2));
  }
  // A non-convex facet: the inset must also stay inside it and be simple.
  for (const dvec2& p : inner)
    if (!inside_polygon(outer, p)) return false;
  for (size_t i = 0; i < k; ++i) {
    const dvec2 &a = inner[i], &b = inner[(i + 1) % k];
    for (size_t j = 0; j < k; ++j) {
      if (segments_cross(a, b, outer[j], outer[(j + 1) % k])) return false;
      if (j != i && j != (i + 1) % k && (j + 1) % k != i &&
          segments_cross(a, b, inner[j], inner[(j + 1) % k]))
        return false;
    }
  }
  return true;
}

}  // namespace slv::algo::offset_detail
