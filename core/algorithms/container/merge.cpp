#include "algorithms/container/merge.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace slv::algo {

namespace {

// Welds points closer than eps: grid cells of size eps, each point compared with the
// representatives in its 27 neighbouring cells. First come, first served.
class WeldGrid {
 public:
  explicit WeldGrid(double eps, size_t expected) : eps_(eps), inv_(eps > 0 ? 1.0 / eps : 0.0) {
    cells_.reserve(expected);
  }
  uint32_t insert(const glm::dvec3& p, std::vector<glm::dvec3>& reps) {
    if (eps_ <= 0 || !std::isfinite(inv_)) return exact(p, reps);
    int64_t c[3];
    for (int k = 0; k < 3; ++k) {
      const double x = std::floor(p[k] * inv_);
      // Beyond 2^52 cells the grid is meaningless; fall back to identical points.
      if (!(std::fabs(x) < 4.5e15)) return exact(p, reps);
      c[k] = int64_t(x);
    }
    const double eps2 = eps_ * eps_;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells_.end()) continue;
          for (uint32_t r = it->second; r != kEnd; r = next_[r]) {
            const glm::dvec3 d = reps[r] - p;
            if (glm::dot(d, d) <= eps2) return r;
          }
        }
    const uint32_t id = add(p, reps);
    auto [it, fresh] = cells_.try_emplace(key(c[0], c[1], c[2]), id);
    if (!fresh) {
      next_[id] = it->second;
      it->second = id;
    }
    return id;
  }

 private:
  static constexpr uint32_t kEnd = 0xffffffffu;
  static uint64_t key(int64_t x, int64_t y, int64_t z) {
    uint64_t h = uint64_t(x) * 0x9E3779B97F4A7C15ull;
    h ^= uint64_t(y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= uint64_t(z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return h;
  }
  uint32_t add(const glm::dvec3& p, std::vector<glm::dvec3>& reps) {
    reps.push_back(p);
    next_.push_back(kEnd);
    return uint32_t(reps.size() - 1);
  }
  uint32_t exact(const glm::dvec3& p, std::vector<glm::dvec3>& reps) {
    uint64_t b[3];
    std::memcpy(b, &p, sizeof b);
    const uint64_t k = key(int64_t(b[0]), int64_t(b[1] * 31 + 7), int64_t(b[2] * 131 + 3));
    auto [lo, hi] = exact_.equal_range(k);
    for (auto it = lo; it != hi; ++it)
      if (reps[it->second] == p) return it->second;
    const uint32_t id = add(p, reps);
    exact_.emplace(k, id);
    return id;
  }
  double eps_, inv_;
  std::unordered_map<uint64_t, uint32_t> cells_;  // cell -> first representative
  std::unordered_multimap<uint64_t, uint32_t> exact_;
  std::vector<uint32_t> next_;                     // representatives chained per cell
};

glm::dvec3 apply(const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

}  // namespace

std::string MergeResult::summary() const {
  std::ostringstream os;
  if (build.boundary_edges) {
    os << build.boundary_edges << " boundary edge" << (build.boundary_edges == 1 ? "" : "s") << ":";
    size_t shown = 0;
    for (const BoundarySource& b : boundary) {
      if (shown++ == 6) { os << " ..."; break; }
      os << (shown > 1 ? ";" : "") << " " << (b.origin.empty() ? "<piece>" : b.origin) << " facet"
         << (b.facets.size() == 1 ? "" : "s");
      for (size_t i = 0; i < b.facets.size() && i < 8; ++i) os << (i ? ", " : " ") << b.facets[i];
      if (b.facets.size() > 8) os << ", ...";
    }
  }
  // The build's own repairs (flips, non-manifold edges), without its boundary part.
  qe::BuildReport rest = build;
  rest.boundary_edges = 0;
  const std::string more = rest.summary();
  if (!more.empty()) os << (os.tellp() > 0 ? "; " : "") << more;
  return os.str();
}

double default_weld_epsilon(double merged_diagonal, double smallest_piece_diagonal) {
  constexpr double kOfScene = 1e-4, kOfPiece = 4e-4;
  double eps = kOfScene * merged_diagonal;
  if (smallest_piece_diagonal > 0) eps = std::min(eps, kOfPiece * smallest_piece_diagonal);
  return eps;
}

MergeResult merge_pieces(const std::vector<MergePiece>& pieces, double mergeepsilon, qe::Mesh& out) {
  MergeResult r;
  // Transformed positions of every input vertex, and the bounding box.
  std::vector<glm::dvec3> world;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  bool all_normals = !pieces.empty(), all_texcoords = !pieces.empty();
  double smallest_piece = 0;  // the smallest diagonal of a piece with facets, as placed
  for (const MergePiece& p : pieces) {
    r.piece_vertex_start.push_back(uint32_t(world.size()));
    if (!p.soup) continue;
    glm::dvec3 plo(std::numeric_limits<double>::infinity()), phi(-std::numeric_limits<double>::infinity());
    for (const glm::dvec3& v : p.soup->positions) {
      const glm::dvec3 w = apply(p.transform, v);
      world.push_back(w);
      if (std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z)) {
        plo = glm::min(plo, w);
        phi = glm::max(phi, w);
      }
    }
    if (phi.x >= plo.x) {
      lo = glm::min(lo, plo);
      hi = glm::max(hi, phi);
      const double d = glm::length(phi - plo);
      if (p.soup->facet_count() > 0 && d > 0 && (smallest_piece == 0 || d < smallest_piece)) smallest_piece = d;
    }
    all_normals &= p.soup->normals.size() == p.soup->positions.size() && !p.soup->positions.empty();
    all_texcoords &= p.soup->texcoords.size() == p.soup->positions.size() && !p.soup->positions.empty();
  }
  r.piece_vertex_start.push_back(uint32_t(world.size()));
  r.input_vertices = world.size();
  const double diag = world.empty() || !(hi.x >= lo.x) ? 0.0 : glm::length(hi - lo);
  r.epsilon = mergeepsilon > 0 ? mergeepsilon : default_weld_epsilon(diag, smallest_piece);

  // Weld.
  qe::PolygonSoup& s = r.soup;
  WeldGrid grid(r.epsilon, world.size());
  r.vertex_of.resize(world.size());
  for (size_t i = 0; i < world.size(); ++i) r.vertex_of[i] = grid.insert(world[i], s.positions);
  r.welded_vertices = s.positions.size();
  const size_t nv = s.positions.size();

  // Facets (reversed for mirroring transforms) and attributes.
  bool any_surface = false, any_vertex_attr = false;
  for (const MergePiece& p : pieces)
    if (p.soup) {
      any_surface |= !p.soup->facet_surface.empty();
      any_vertex_attr |= !p.soup->vertex_corner.empty() || !p.soup->vertex_sharpness.empty();
    }
  if (any_vertex_attr) {
    s.vertex_corner.assign(nv, 0);
    s.vertex_sharpness.assign(nv, 0.0f);
  }
  if (all_normals) s.normals.assign(nv, glm::dvec3(0.0));
  // Texture coordinates: a welded vertex takes the first value it is given; a corner
  // that brings another (two pieces' seams meeting, a piece's own seam) keeps its own.
  std::vector<uint8_t> has_texcoord;
  if (all_texcoords) {
    s.texcoords.assign(nv, glm::dvec3(0.0));
    has_texcoord.assign(nv, 0);
  }
  s.facet_start.push_back(0);
  std::vector<uint32_t> loop;
  std::vector<glm::dvec3> loop_uv;
  for (uint32_t pi = 0; pi < pieces.size(); ++pi) {
    const MergePiece& p = pieces[pi];
    if (!p.soup) continue;
    const qe::PolygonSoup& ps = *p.soup;
    const uint32_t base = r.piece_vertex_start[pi];
    const uint32_t pv = uint32_t(ps.positions.size());
    auto merged = [&](uint32_t v) { return v < pv ? r.vertex_of[base + v] : qe::kNone; };
    const bool mirrored = glm::determinant(glm::dmat3(p.transform)) < 0;
    // Normals transform by the inverse transpose; welded vertices average them.
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(p.transform)));
    std::vector<std::pair<uint32_t, glm::dvec3>> seams;  // the piece's corner overrides, by corner
    if (all_texcoords) {
      seams = ps.corner_texcoords;
      std::sort(seams.begin(), seams.end(), [](const auto& a, const auto& c) { return a.first < c.first; });
    }
    auto corner_uv = [&](uint32_t i) {
      const auto it = std::lower_bound(seams.begin(), seams.end(), i,
                                       [](const auto& c, uint32_t k) { return c.first < k; });
      if (it != seams.end() && it->first == i) return it->second;
      const uint32_t v = ps.facet_vertices[i];
      return v < pv ? ps.texcoords[v] : glm::dvec3(0.0);
    };
    for (size_t f = 0; f < ps.facet_count(); ++f) {
      const uint32_t b = ps.facet_start[f], e = ps.facet_start[f + 1];
      loop.clear();
      if (b <= e && e <= ps.facet_vertices.size())
        for (uint32_t i = b; i < e; ++i) loop.push_back(merged(ps.facet_vertices[i]));
      // Invalid references stay invalid (kNone) so the builder reports the facet.
      if (mirrored) std::reverse(loop.begin(), loop.end());
      if (all_texcoords) {
        loop_uv.clear();
        for (uint32_t i = b; i < b + loop.size(); ++i) loop_uv.push_back(corner_uv(i));
        if (mirrored) std::reverse(loop_uv.begin(), loop_uv.end());
        const uint32_t first = uint32_t(s.facet_vertices.size());
        for (size_t k = 0; k < loop.size(); ++k) {
          const uint32_t m = loop[k];
          if (m >= nv) continue;
          if (!has_texcoord[m]) {
            has_texcoord[m] = 1;
            s.texcoords[m] = loop_uv[k];
          } else if (s.texcoords[m] != loop_uv[k]) {
            s.corner_texcoords.emplace_back(first + uint32_t(k), loop_uv[k]);
          }
        }
      }
      s.add_facet(loop.data(), loop.size());
      r.facet_piece.push_back(pi);
      r.facet_local.push_back(uint32_t(f));
      if (any_surface) s.facet_surface.push_back(f < ps.facet_surface.size() ? ps.facet_surface[f] : -1);
    }
    for (const qe::EdgeTag& t : ps.edge_tags) {
      const uint32_t a = merged(t.v0), c = merged(t.v1);
      if (a != qe::kNone && c != qe::kNone) s.edge_tags.push_back({a, c, t.sharpness});
    }
    for (uint32_t v = 0; v < pv; ++v) {
      const uint32_t m = r.vertex_of[base + v];
      if (any_vertex_attr) {
        if (v < ps.vertex_corner.size()) s.vertex_corner[m] |= ps.vertex_corner[v];
        if (v < ps.vertex_sharpness.size()) s.vertex_sharpness[m] = std::max(s.vertex_sharpness[m], ps.vertex_sharpness[v]);
      }
      if (all_normals) s.normals[m] += normal_matrix * ps.normals[v];
    }
  }
  if (all_normals)
    for (glm::dvec3& n : s.normals) {
      const double len = glm::length(n);
      if (len > 0) n /= len;
    }

  r.build = qe::build_mesh(s, out);
  // Boundary edges by piece.
  std::vector<int32_t> slot(pieces.size(), -1);
  for (uint32_t mf : r.build.boundary_facets) {
    const uint32_t pi = r.facet_piece[mf];
    if (slot[pi] < 0) {
      slot[pi] = int32_t(r.boundary.size());
      r.boundary.push_back({pieces[pi].origin, 0, {}});
    }
    r.boundary[slot[pi]].facets.push_back(r.facet_local[mf]);
  }
  for (qe::Index ed = 0; ed < out.edge_capacity(); ++ed) {
    if (!out.edge_alive(ed) || !out.is_boundary_edge(ed)) continue;
    const qe::QEdge e = qe::primal(ed);
    const qe::Index f = out.is_hole(out.left(e)) ? out.right(e) : out.left(e);
    if (f == qe::kNone || f >= r.build.face_facet.size() || r.build.face_facet[f] == qe::kNone) continue;
    const int32_t sl = slot[r.facet_piece[r.build.face_facet[f]]];
    if (sl >= 0) ++r.boundary[sl].edges;
  }
  return r;
}

void update_merged_positions(const std::vector<MergePiece>& pieces, MergeResult& r, qe::Mesh& mesh) {
  std::vector<uint8_t> done(r.soup.positions.size(), 0);
  for (uint32_t pi = 0; pi < pieces.size() && pi + 1 < r.piece_vertex_start.size(); ++pi) {
    const MergePiece& p = pieces[pi];
    if (!p.soup) continue;
    const uint32_t base = r.piece_vertex_start[pi];
    const uint32_t n = std::min<uint32_t>(uint32_t(p.soup->positions.size()), r.piece_vertex_start[pi + 1] - base);
    for (uint32_t v = 0; v < n; ++v) {
      const uint32_t m = r.vertex_of[base + v];
      if (done[m]) continue;
      done[m] = 1;
      r.soup.positions[m] = apply(p.transform, p.soup->positions[v]);
    }
  }
  qe::update_positions(r.soup, r.build, mesh);
}

}  // namespace slv::algo
