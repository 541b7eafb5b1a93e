// Doo and Sabin 1978, dual and approximating, with Chaikin's rule on sharp curves.
//
// Each corner (f, v) of a parent face has an "image": a child vertex, or two or three
// where sharp edges meet.
//  - no sharp edge at the corner: the Doo-Sabin point sum_j alpha_ij v_j of face f,
//    alpha_ii = 1/4 + 5/(4n), alpha_ij = (3 + 2 cos(2 pi (i-j)/n)) / (4n);
//  - one sharp (or boundary) edge e = (v, w) at the corner: Q(e, v) = 3/4 v + 1/4 w,
//    the Chaikin point, shared by the faces on both sides of e;
//  - both edges sharp: Q(e_prev, v), Q(e_next, v), with the pinned P(v) = v between them
//    when v is a corner (vertex sharpness, or 3+ sharp edges).
// Child faces: one per parent face (the images of its corners), one quad per smooth edge,
// and one per "sector" of each vertex (the faces between two consecutive sharp edges;
// the whole ring when there are none), closed through P(v) at corners. Sharp edges get
// no edge face: both sides share the child edge Q(e, a)-Q(e, b), so the crease polygon
// is cut by Chaikin's rule (1/4, 3/4) at every level and stays one polyline. Semi-sharp
// s < 1: Q blends s * Chaikin + (1 - s) * the mean of the two Doo-Sabin points.
// Origins (face_origin.h): a face face has its parent face's; an edge face joins the
// edge's two faces', a vertex (sector) face its sector's faces' (OriginJoin).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "algorithms/subdivision/crease.h"
#include "algorithms/subdivision/face_origin.h"
#include "algorithms/subdivision/other_refiners.h"

namespace slv::algo::subdiv {

namespace {

class DooSabinRefiner {
 public:
  DooSabinRefiner(const Level& p, Level& c, StencilTable& t) : p_(p), c_(c), t_(t), w_(t) {}

  void run() {
    const uint32_t nv = p_.vertex_count, nf = p_.face_count(), ne = p_.edge_count();
    t_.clear();
    c_ = Level();
    c_.face_begin.assign(1, 0);
    ds_id_.assign(p_.face_verts.size(), kNoIndex);
    q_id_.assign(2 * size_t(ne), kNoIndex);
    p_id_.assign(nv, kNoIndex);
    corner_face_.resize(p_.face_verts.size());
    for (uint32_t f = 0; f < nf; ++f)
      for (uint32_t k = p_.face_begin[f]; k < p_.face_begin[f + 1]; ++k) corner_face_[k] = f;
    rule_.resize(nv);
    for (uint32_t v = 0; v < nv; ++v) {
      uint32_t sharp = 0;
      for (uint32_t k = p_.vedge_begin[v]; k < p_.vedge_begin[v + 1]; ++k) sharp += is_sharp(p_.vedges[k]);
      sharp_count_.push_back(sharp);
      rule_[v] = p_.vertex_sharpness[v] > 0.0f ? Rule::Corner
                 : sharp == 0 ? Rule::Smooth : sharp == 1 ? Rule::Dart : sharp == 2 ? Rule::Crease : Rule::Corner;
    }
    // Face faces.
    for (uint32_t f = 0; f < nf; ++f) {
      poly_.clear();
      for (uint32_t k = p_.face_begin[f]; k < p_.face_begin[f + 1]; ++k) corner_images(k, poly_);
      emit_face(poly_, hole(f), origin(f));
    }
    // Edge faces (smooth interior edges only).
    for (uint32_t e = 0; e < ne; ++e) {
      if (is_sharp(e)) continue;
      const uint32_t f0 = p_.edge_faces[2 * e], f1 = p_.edge_faces[2 * e + 1];
      const uint32_t k0 = p_.corner_of_edge(f0, e), k1 = p_.corner_of_edge(f1, e);  // k0: a -> b in f0
      poly_.clear();
      poly_.push_back(image_toward_prev(next_corner(k0)));  // (f0, b)
      poly_.push_back(image_toward_next(k0));               // (f0, a)
      poly_.push_back(image_toward_prev(next_corner(k1)));  // (f1, a)
      poly_.push_back(image_toward_next(k1));               // (f1, b)
      OriginJoin join;
      join.add(origin(f0));
      join.add(origin(f1));
      emit_face(poly_, hole(f0) || hole(f1), join.origin());
    }
    // Vertex (sector) faces.
    for (uint32_t v = 0; v < nv; ++v) vertex_faces(v);

    c_.vertex_count = t_.rows();
    build_edges(c_);
    build_incidence(c_);
    for (uint32_t e = 0; e < c_.edge_count(); ++e)
      if (c_.is_boundary_edge(e)) c_.edge_sharpness[e] = kInfiniteSharpness;
    for (const auto& s : sharp_segments_) {
      const uint32_t e = c_.find_edge(s.a, s.b);
      if (e != kNoIndex && !c_.is_boundary_edge(e)) c_.edge_sharpness[e] = s.sharpness;
    }
    c_.vertex_sharpness.resize(c_.vertex_count, 0.0f);
    c_.vertex_corner.resize(c_.vertex_count, 0);
  }

 private:
  struct Segment {
    uint32_t a, b;
    float sharpness;
  };

  bool is_sharp(uint32_t e) const { return p_.edge_sharpness[e] > 0.0f || p_.is_boundary_edge(e); }
  bool hole(uint32_t f) const { return !p_.face_hole.empty() && p_.face_hole[f]; }
  // kNoIndex when the parent tracks no origins (then none are written).
  uint32_t origin(uint32_t f) const { return p_.face_origin.empty() ? kNoIndex : p_.face_origin[f]; }
  uint32_t next_corner(uint32_t k) const {
    const uint32_t f = corner_face_[k], b = p_.face_begin[f];
    return b + (k - b + 1) % p_.face_size(f);
  }
  uint32_t prev_corner(uint32_t k) const {
    const uint32_t f = corner_face_[k], b = p_.face_begin[f], n = p_.face_size(f);
    return b + (k - b + n - 1) % n;
  }
  uint32_t e_next(uint32_t k) const { return p_.face_edges[k]; }
  uint32_t e_prev(uint32_t k) const { return p_.face_edges[prev_corner(k)]; }
  bool vertex_pinned_alone(uint32_t v) const { return rule_[v] == Rule::Corner && sharp_count_[v] == 0; }

  // The images of corner k in face order.
  void corner_images(uint32_t k, std::vector<uint32_t>& out) {
    const uint32_t v = p_.face_verts[k];
    const bool sp = is_sharp(e_prev(k)), sn = is_sharp(e_next(k));
    if (vertex_pinned_alone(v)) {
      out.push_back(pinned(v));
    } else if (!sp && !sn) {
      out.push_back(doo_sabin(k));
    } else if (sp && !sn) {
      out.push_back(chaikin(e_prev(k), v));
    } else if (!sp && sn) {
      out.push_back(chaikin(e_next(k), v));
    } else {
      out.push_back(chaikin(e_prev(k), v));
      if (rule_[v] == Rule::Corner) out.push_back(pinned(v));
      out.push_back(chaikin(e_next(k), v));
    }
  }
  uint32_t image_toward_next(uint32_t k) {
    imgs_.clear();
    corner_images(k, imgs_);
    return imgs_.back();
  }
  uint32_t image_toward_prev(uint32_t k) {
    imgs_.clear();
    corner_images(k, imgs_);
    return imgs_.front();
  }

  // The faces around v in counter-clockwise order (across e_prev), split into sectors
  // at sharp edges. A boundary vertex starts at the face after the boundary.
  void vertex_faces(uint32_t v) {
    const uint32_t nvf = p_.vface_count(v);
    if (nvf == 0 || vertex_pinned_alone(v)) return;
    uint32_t start = kNoIndex;
    int best = -1;
    for (uint32_t i = p_.vface_begin[v]; i < p_.vface_begin[v + 1]; ++i) {
      const uint32_t k = corner_in(p_.vfaces[i], v);
      const uint32_t e = e_next(k);
      const int score = p_.is_boundary_edge(e) ? 2 : is_sharp(e) ? 1 : 0;
      if (score > best) { best = score; start = k; }
    }
    const bool has_sharp = sharp_count_[v] > 0;
    const bool corner = rule_[v] == Rule::Corner;
    poly_.clear();
    uint32_t sector_faces = 0;
    bool sector_hole = false;
    sector_origin_ = OriginJoin();
    uint32_t sector_start = e_next(start);
    uint32_t k = start;
    for (uint32_t step = 0; step < nvf; ++step) {
      imgs_.clear();
      corner_images(k, imgs_);
      ++sector_faces;
      sector_hole |= hole(corner_face_[k]);
      sector_origin_.add(origin(corner_face_[k]));
      if (imgs_.size() == 1) poly_.push_back(imgs_[0]);
      const uint32_t ep = e_prev(k);
      const uint32_t f = corner_face_[k];
      const uint32_t g = p_.edge_faces[2 * ep] == f ? p_.edge_faces[2 * ep + 1] : p_.edge_faces[2 * ep];
      if (has_sharp && is_sharp(ep)) {  // the sector ends here
        close_sector(v, corner, sector_faces, sector_hole, sector_start, ep);
        sector_faces = 0;
        sector_hole = false;
        sector_origin_ = OriginJoin();
        sector_start = ep;
        poly_.clear();
      }
      if (g == kNoIndex) break;
      k = corner_in(g, v);
      if (k == start) break;
    }
    if (!has_sharp && sector_faces >= 3) emit_face(poly_, sector_hole, sector_origin_.origin());
  }

  float sharpness_of(uint32_t e) const {
    return p_.is_boundary_edge(e) ? kInfiniteSharpness : p_.edge_sharpness[e];
  }

  // A sector from sharp edge e_start (counter-clockwise) to e_end. Its face is the
  // images of its faces, closed through P(v) at a corner; a sector of one face has no
  // face of its own (its face face already holds the images). Either way the crease
  // goes on through v: Q(e_start)-P-Q(e_end) at a corner, the chord Q(e_end)-Q(e_start)
  // otherwise, with the decayed sharpness of the weaker edge.
  void close_sector(uint32_t v, bool corner, uint32_t sector_faces, bool sector_hole, uint32_t e_start,
                    uint32_t e_end) {
    const uint32_t qa = chaikin(e_start, v), qb = chaikin(e_end, v);
    if (corner) {
      const uint32_t pv = pinned(v);
      sharp_segments_.push_back({qa, pv, decay(sharpness_of(e_start))});
      sharp_segments_.push_back({qb, pv, decay(sharpness_of(e_end))});
      if (sector_faces >= 2) poly_.push_back(pv);
    } else if (rule_[v] == Rule::Crease) {
      sharp_segments_.push_back({qa, qb, decay(std::min(sharpness_of(e_start), sharpness_of(e_end)))});
    }
    if (sector_faces >= 2) emit_face(poly_, sector_hole, sector_origin_.origin());
  }
  uint32_t corner_in(uint32_t f, uint32_t v) const {
    for (uint32_t k = p_.face_begin[f]; k < p_.face_begin[f + 1]; ++k)
      if (p_.face_verts[k] == v) return k;
    return kNoIndex;
  }

  void emit_face(std::vector<uint32_t>& poly, bool is_hole, uint32_t origin) {
    // Drop repeated consecutive vertices (the images of a pinned or dart vertex).
    std::vector<uint32_t>& q = clean_;
    q.clear();
    for (uint32_t x : poly)
      if (q.empty() || q.back() != x) q.push_back(x);
    while (q.size() > 1 && q.front() == q.back()) q.pop_back();
    if (q.size() < 3) return;
    c_.face_verts.insert(c_.face_verts.end(), q.begin(), q.end());
    c_.face_begin.push_back(static_cast<uint32_t>(c_.face_verts.size()));
    c_.face_hole.push_back(is_hole);
    if (!p_.face_origin.empty()) c_.face_origin.push_back(origin);
  }

  // ---- child vertices: ids in creation order, one table row each --------------------
  uint32_t new_vertex() {
    w_.end_row();
    return t_.rows() - 1;
  }
  void write_doo_sabin(uint32_t k, double scale) {
    const uint32_t f = corner_face_[k], b = p_.face_begin[f], n = p_.face_size(f), i = k - b;
    for (uint32_t j = 0; j < n; ++j) {
      const uint32_t d = (j + n - i) % n;
      const double a = d == 0 ? 0.25 + 5.0 / (4.0 * n)
                              : (3.0 + 2.0 * std::cos(2.0 * std::numbers::pi * d / n)) / (4.0 * n);
      w_.add(p_.face_verts[b + j], a * scale);
    }
  }
  uint32_t doo_sabin(uint32_t k) {
    if (ds_id_[k] != kNoIndex) return ds_id_[k];
    write_doo_sabin(k, 1.0);
    return ds_id_[k] = new_vertex();
  }
  uint32_t chaikin(uint32_t e, uint32_t v) {
    const uint32_t end = p_.edge_verts[2 * e] == v ? 0 : 1;
    uint32_t& id = q_id_[2 * e + end];
    if (id != kNoIndex) return id;
    const float s = p_.is_boundary_edge(e) ? kInfiniteSharpness : p_.edge_sharpness[e];
    const double sharp = s >= 1.0f ? 1.0 : s;
    w_.add(v, 0.75 * sharp);
    w_.add(p_.other_vertex(e, v), 0.25 * sharp);
    if (sharp < 1.0) {  // blend with the mean of the two smooth points at this corner
      for (int side = 0; side < 2; ++side) {
        const uint32_t f = p_.edge_faces[2 * e + side];
        write_doo_sabin(corner_in(f, v), 0.5 * (1.0 - sharp));
      }
    }
    id = new_vertex();
    // The crease segment along e, once both of its Chaikin points exist.
    const uint32_t other = q_id_[2 * e + (1 - end)];
    if (other != kNoIndex) sharp_segments_.push_back({id, other, decay(s)});
    return id;
  }
  uint32_t pinned(uint32_t v) {
    if (p_id_[v] != kNoIndex) return p_id_[v];
    w_.add(v, 1.0);
    p_id_[v] = new_vertex();
    return p_id_[v];
  }

  const Level& p_;
  Level& c_;
  StencilTable& t_;
  RowWriter w_;
  std::vector<uint32_t> ds_id_, q_id_, p_id_, corner_face_, sharp_count_;
  std::vector<Rule> rule_;
  std::vector<uint32_t> poly_, imgs_, clean_;
  std::vector<Segment> sharp_segments_;
  OriginJoin sector_origin_;  // the origins of the sector being walked
};

}  // namespace

void refine_doo_sabin(const Level& parent, Level& child, StencilTable& table) {
  DooSabinRefiner(parent, child, table).run();
}

}  // namespace slv::algo::subdiv
