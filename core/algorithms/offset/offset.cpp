// Offsetter: topology once per rebuild, positions per update.
//
// Output vertex layout (so an update is a handful of flat loops):
//   [0, U)                top vertex of each used input vertex: p + (h/2) n
//   [U, 2U)               its bottom vertex: p - (h/2) n
//   [rim_base_, ...)      ANGULAR/ROUNDED: S - 1 rim vertices per boundary corner
//                         (S = 2 angular: the wedge apex; S = kRoundedSegments rounded)
//   [inner_base_, ...)    PERFORATED: two per corner of a facet with a hole (inner top,
//                         inner bottom)
// Facets: top copies keep the input's orientation, bottom copies are reversed, and
// every rim, frame and wall quad is wound so each edge is used once in each direction.
#include "algorithms/offset/offset.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "algorithms/offset/offset_geometry.h"
#include "algorithms/offset/self_intersections.h"
#include "util/parallel.h"

namespace slv::algo {

using glm::dvec3;
using namespace offset_detail;

namespace {

// Checked before any state changes, so a bad call leaves the last result intact.
void check_input(const qe::Mesh& input, double height, double width) {
  for (size_t v = 0; v < input.position.size(); ++v) {
    const glm::dvec3& p = input.position[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("offset: input vertex " + std::to_string(v) +
                                  " has a non-finite position");
  }
  if (!std::isfinite(height))
    throw std::invalid_argument("offset: height must be a finite number, got " +
                                std::to_string(height));
  if (!std::isfinite(width))
    throw std::invalid_argument("offset: width must be a finite number, got " +
                                std::to_string(width));
}

int rim_segments(OffsetType type) {
  switch (type) {
    case OffsetType::Angular: return 2;
    case OffsetType::Rounded: return kRoundedSegments;
    case OffsetType::Perforated: return 1;  // a flat wall: no rim vertices
  }
  return 2;
}

}  // namespace

void Offsetter::rebuild(const qe::Mesh& input, OffsetType type, double height,
                        double width) {
  check_input(input, height, width);
  if (type != OffsetType::Angular && type != OffsetType::Rounded &&
      type != OffsetType::Perforated)
    throw std::invalid_argument("offset: unknown type " +
                                std::to_string(static_cast<int>(type)));
  type_ = type;
  half_height_ = std::abs(height) / 2;
  width_ = std::max(width, 0.0);
  topo_ = extract_topology(input);
  face_surface_ = input.face_surface;
  input_position_.clear();
  refresh_input(input);
  if (type_ == OffsetType::Perforated) classify_holes();
  build_topology();
  evaluate_positions();
  ++stats_.topology_builds;
  auto_check();
}

void Offsetter::update(const qe::Mesh& input, double height, double width) {
  check_input(input, height, width);
  if (input.vertex_count() != topo_.vertex_count || input.face_count() != topo_.face_count ||
      input.edge_count() != topo_.edge_count || result_.vertex_count() == 0) {
    rebuild(input, type_, height, width);
    return;
  }
  half_height_ = std::abs(height) / 2;
  width_ = std::max(width, 0.0);
  const bool moved = refresh_input(input);
  if (type_ == OffsetType::Perforated && (moved || width_ != classified_width_) &&
      classify_holes()) {
    build_topology();  // a hole appeared or vanished: the topology changed
    evaluate_positions();
    ++stats_.topology_builds;
    auto_check();
    return;
  }
  evaluate_positions();
  ++stats_.geometry_updates;
  auto_check();
}

bool Offsetter::refresh_input(const qe::Mesh& input) {
  if (input.position == input_position_) return false;
  input_position_ = input.position;
  vertex_normals(input_position_, topo_, vertex_normal_, normal_scratch_);
  if (type_ == OffsetType::Perforated) {
    inset_mitres(input_position_, topo_, inset_mitre_, corner_ok_, facet_normal_);
    rim_mitre_.clear();
  } else {
    rim_mitres(input_position_, topo_, vertex_normal_, rim_mitre_);
    inset_mitre_.clear();
    corner_ok_.clear();
  }
  classified_width_ = -1;  // positions moved: holes must be re-checked
  return true;
}

bool Offsetter::classify_holes() {
  const size_t nf = topo_.facet_count();
  const bool resized = facet_hole_.size() != nf;
  facet_hole_.resize(nf, 0);
  bool changed_half[2] = {false, false};
  util::parallel_halves(nf, kParallelItems, [&](size_t f0, size_t f1) {
    HoleScratch scratch;
    bool changed = false;
    for (size_t f = f0; f < f1; ++f) {
      const uint8_t h = hole_fits(input_position_, topo_, f, inset_mitre_, corner_ok_,
                                  facet_normal_, width_, scratch);
      if (h != facet_hole_[f]) changed = true;
      facet_hole_[f] = h;
    }
    changed_half[f0 == 0 ? 0 : 1] = changed;
  });
  classified_width_ = width_;
  return resized || changed_half[0] || changed_half[1];
}

void Offsetter::build_topology() {
  const InputTopology& t = topo_;
  // Vertices.
  out_of_vertex_.assign(t.vertex_count, qe::kNone);
  uint32_t used = 0;
  for (qe::Index v : t.facet_vertex)
    if (out_of_vertex_[v] == qe::kNone) out_of_vertex_[v] = used++;
  used_vertices_ = used;
  const int S = rim_segments(type_);
  rim_base_ = 2 * used;
  const uint32_t rim_count = static_cast<uint32_t>(t.loop_vertex.size()) * (S - 1);
  inner_base_ = rim_base_ + rim_count;
  uint32_t next = inner_base_;
  inner_of_corner_.assign(t.facet_vertex.size(), qe::kNone);
  if (type_ == OffsetType::Perforated) {
    for (size_t f = 0; f < t.facet_count(); ++f) {
      if (!facet_hole_[f]) continue;
      for (uint32_t c = t.facet_start[f]; c < t.facet_start[f + 1]; ++c) {
        inner_of_corner_[c] = next;
        next += 2;
      }
    }
  }
  qe::PolygonSoup soup;
  soup.positions.assign(next, dvec3(0.0));  // evaluated after the build
  soup.facet_start.push_back(0);
  std::vector<uint32_t> corners;
  auto add = [&](std::initializer_list<uint32_t> vs, int32_t surf) {
    soup.add_facet(vs);
    soup.facet_surface.push_back(surf);
  };
  auto top = [&](qe::Index v) { return out_of_vertex_[v]; };
  auto bottom = [&](qe::Index v) { return out_of_vertex_[v] + used; };
  auto surface = [&](qe::Index face) {
    return face < t.face_count && face < face_surface_.size() ? face_surface_[face] : -1;
  };
  // Facets: slab copies or perforated frames.
  for (size_t f = 0; f < t.facet_count(); ++f) {
    const uint32_t s = t.facet_start[f], e = t.facet_start[f + 1];
    const int32_t surf = surface(t.facet_face[f]);
    const bool hole = type_ == OffsetType::Perforated && facet_hole_[f];
    if (!hole) {
      corners.clear();
      for (uint32_t c = s; c < e; ++c) corners.push_back(top(t.facet_vertex[c]));
      soup.add_facet(corners.data(), corners.size());
      soup.facet_surface.push_back(surf);
      corners.clear();
      for (uint32_t c = e; c-- > s;) corners.push_back(bottom(t.facet_vertex[c]));
      soup.add_facet(corners.data(), corners.size());
      soup.facet_surface.push_back(surf);
      continue;
    }
    for (uint32_t c = s; c < e; ++c) {
      const uint32_t d = c + 1 < e ? c + 1 : s;
      const qe::Index a = t.facet_vertex[c], b = t.facet_vertex[d];
      const uint32_t ia = inner_of_corner_[c], ib = inner_of_corner_[d];
      add({top(a), top(b), ib, ia}, surf);                 // top beam
      add({ia + 1, ib + 1, bottom(b), bottom(a)}, surf);   // bottom beam
      add({ia, ib, ib + 1, ia + 1}, surf);                 // hole wall
    }
  }
  // Boundary rims: profile P_0 = top, P_1 .. P_{S-1} rim vertices, P_S = bottom.
  for (size_t l = 0; l < t.loop_count(); ++l) {
    const uint32_t s = t.loop_start[l], e = t.loop_start[l + 1];
    for (uint32_t c = s; c < e; ++c) {
      const uint32_t d = c + 1 < e ? c + 1 : s;
      const qe::Index a = t.loop_vertex[c], b = t.loop_vertex[d];
      const int32_t surf = surface(t.loop_face[c]);
      auto profile = [&](uint32_t corner, qe::Index v, int k) -> uint32_t {
        if (k == 0) return top(v);
        if (k == S) return bottom(v);
        return rim_base_ + corner * (S - 1) + (k - 1);
      };
      for (int k = 0; k < S; ++k)
        add({profile(d, b, k), profile(c, a, k), profile(c, a, k + 1), profile(d, b, k + 1)},
            surf);
    }
  }
  // The soup is consistently oriented and manifold by construction, except where the
  // input has a vertex on two boundary loops: the builder splits such bow-ties, and
  // vertex_source tells evaluate_positions() where the copies come from.
  report_ = qe::build_mesh(soup, result_);
}

void Offsetter::evaluate_positions() {
  const InputTopology& t = topo_;
  std::vector<dvec3>& out = result_.position;
  const double hh = half_height_, w = width_;
  const std::vector<dvec3>& p = input_position_;
  const std::vector<dvec3>& n = vertex_normal_;
  const uint32_t used = used_vertices_;
  // Every loop below writes each output vertex from one input element: the halves of
  // a loop never write the same place.
  util::parallel_halves(t.vertex_count, kParallelItems, [&](size_t v0, size_t v1) {
    for (size_t v = v0; v < v1; ++v) {
      const uint32_t o = out_of_vertex_[v];
      if (o == qe::kNone) continue;
      out[o] = p[v] + hh * n[v];
      out[o + used] = p[v] - hh * n[v];
    }
  });
  const int S = rim_segments(type_);
  if (S > 1) {
    for (uint32_t c = 0; c < t.loop_vertex.size(); ++c) {
      const qe::Index v = t.loop_vertex[c];
      dvec3* rim = &out[rim_base_ + c * (S - 1)];
      if (type_ == OffsetType::Angular) {
        rim[0] = p[v] + w * rim_mitre_[c];
        continue;
      }
      for (int k = 1; k < S; ++k) {  // ROUNDED: a half circle of radius h/2 about p
        const double a = std::numbers::pi * k / S;
        rim[k - 1] = p[v] + hh * (std::cos(a) * n[v] + std::sin(a) * rim_mitre_[c]);
      }
    }
  }
  if (type_ == OffsetType::Perforated) {
    util::parallel_halves(t.facet_vertex.size(), kParallelItems, [&](size_t c0, size_t c1) {
      for (size_t c = c0; c < c1; ++c) {
        const uint32_t o = inner_of_corner_[c];
        if (o == qe::kNone) continue;
        const qe::Index v = t.facet_vertex[c];
        const dvec3 q = p[v] + w * inset_mitre_[c];
        out[o] = q + hh * n[v];
        out[o + 1] = q - hh * n[v];
      }
    });
  }
  const size_t first_copy = out.size() - report_.vertex_source.size();
  for (size_t i = 0; i < report_.vertex_source.size(); ++i)
    out[first_copy + i] = out[report_.vertex_source[i]];
  stats_.self_intersections = static_cast<size_t>(-1);
}

void Offsetter::auto_check() {
  if (auto_check_limit_ > 0) count_self_intersections(auto_check_limit_);
}

size_t Offsetter::count_self_intersections(size_t facet_limit) {
  if (result_.facet_count() > facet_limit) return static_cast<size_t>(-1);
  stats_.self_intersections = count_intersecting_facet_pairs(result_);
  return stats_.self_intersections;
}

}  // namespace slv::algo
