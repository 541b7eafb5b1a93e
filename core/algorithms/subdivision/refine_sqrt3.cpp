// Kobbelt's sqrt(3) subdivision (SIGGRAPH 2000), triangles, approximating.
// Each step inserts the centroid of every triangle, moves every old vertex to
// (1 - alpha_n) v + alpha_n/n sum(neighbours), alpha_n = (4 - 2 cos(2 pi/n)) / 9, and
// flips every old edge, so the mesh turns by 30 degrees and triples its faces.
//
// Sharpness (our choice; Kobbelt's own boundary rule trisects boundary edges every
// second step): a sharp or boundary edge is not flipped, and its triangles keep it as
// they are split 1-to-3; the vertex rule (OpenSubdiv's Smooth/Dart/Crease/Corner with
// fractional blending) pins dart, crease and corner vertices, so a sharp edge stays exactly
// the segment it was while its sharpness lasts, and the surface is C2 elsewhere.
#include <cmath>
#include <numbers>

#include "algorithms/subdivision/crease.h"
#include "algorithms/subdivision/face_origin.h"
#include "algorithms/subdivision/other_refiners.h"

namespace slv::algo::subdiv {

namespace {

void smooth_vertex(const Level& p, uint32_t v, RowWriter& w) {
  const uint32_t n = p.valence(v);
  const double alpha = (4.0 - 2.0 * std::cos(2.0 * std::numbers::pi / n)) / 9.0;
  w.add(v, 1.0 - alpha);
  for (uint32_t k = p.vedge_begin[v]; k < p.vedge_begin[v + 1]; ++k) w.add(p.other_vertex(p.vedges[k], v), alpha / n);
}

void vertex_row(const Level& p, uint32_t v, std::vector<float>& ps, std::vector<float>& cs, RowWriter& w) {
  const uint32_t b = p.vedge_begin[v], n = p.valence(v);
  if (n == 0) {
    w.add(v, 1.0);
    return;
  }
  ps.resize(n);
  cs.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t e = p.vedges[b + i];
    ps[i] = p.is_boundary_edge(e) ? kInfiniteSharpness : p.edge_sharpness[e];
    cs[i] = decay(ps[i]);
  }
  const float pv = p.vertex_sharpness[v], cv = decay(pv);
  const Rule pr = vertex_rule(pv, ps.data(), int(n));
  // Dart vertices are pinned too: sqrt(3) never splits a sharp edge, so both of its ends
  // must stay for the edge to stay where it is.
  const auto fixed = [](Rule r) { return r != Rule::Smooth; };
  if (!fixed(pr)) {
    smooth_vertex(p, v, w);
    return;
  }
  const Rule cr = vertex_rule(cv, cs.data(), int(n));
  const double f = fixed(cr) ? 1.0 : fractional_weight(pv, cv, ps.data(), cs.data(), int(n));
  w.add(v, f);
  if (f < 1.0) {
    w.set_scale(1.0 - f);
    smooth_vertex(p, v, w);
  }
}

}  // namespace

void refine_sqrt3(const Level& p, Level& c, StencilTable& t) {
  const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
  t.clear();
  RowWriter w(t);
  std::vector<float> ps, cs;
  for (uint32_t v = 0; v < nv; ++v) {
    vertex_row(p, v, ps, cs, w);
    w.end_row();
  }
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t b = p.face_begin[f], n = p.face_size(f);
    for (uint32_t k = 0; k < n; ++k) w.add(p.face_verts[b + k], 1.0 / n);
    w.end_row();
  }

  c = Level();
  c.vertex_count = nv + nf;
  c.face_begin.assign(1, 0);
  // Origins (face_origin.h): a sharp edge's triangle lies in its parent face; of the
  // two across a flipped edge, each face keeps the one at the vertex where its own
  // walk of the edge begins (f0 walks a -> b, f1 b -> a), so every face keeps one
  // child per edge: 3.
  const bool track = !p.face_origin.empty();
  auto tri = [&](uint32_t a, uint32_t b, uint32_t d, bool hole, uint32_t origin) {
    c.face_verts.insert(c.face_verts.end(), {a, b, d});
    c.face_begin.push_back(static_cast<uint32_t>(c.face_verts.size()));
    c.face_hole.push_back(hole);
    if (track) c.face_origin.push_back(origin);
  };
  auto origin = [&](uint32_t f) { return track ? p.face_origin[f] : kNoIndex; };
  auto is_hole = [&](uint32_t f) { return f != kNoIndex && !p.face_hole.empty() && p.face_hole[f]; };
  struct Kept { uint32_t a, b; float s; };
  std::vector<Kept> kept;
  for (uint32_t e = 0; e < ne; ++e) {
    const uint32_t f0 = p.edge_faces[2 * e], f1 = p.edge_faces[2 * e + 1];
    const uint32_t k0 = p.corner_of_edge(f0, e);
    const uint32_t b0 = p.face_begin[f0], n0 = p.face_size(f0);
    const uint32_t a = p.face_verts[k0], b = p.face_verts[b0 + (k0 - b0 + 1) % n0];  // a -> b in f0
    const bool sharp = f1 == kNoIndex || p.edge_sharpness[e] > 0.0f;
    if (sharp) {
      tri(a, b, nv + f0, is_hole(f0), origin(f0));
      if (f1 != kNoIndex) tri(b, a, nv + f1, is_hole(f1), origin(f1));
      if (f1 != kNoIndex) kept.push_back({a, b, decay(p.edge_sharpness[e])});
    } else {
      const bool h = is_hole(f0) || is_hole(f1);
      tri(a, nv + f1, nv + f0, h, origin(f0));
      tri(b, nv + f0, nv + f1, h, origin(f1));
    }
  }
  build_edges(c);
  build_incidence(c);
  for (uint32_t e = 0; e < c.edge_count(); ++e)
    if (c.is_boundary_edge(e)) c.edge_sharpness[e] = kInfiniteSharpness;
  for (const Kept& k : kept) {
    const uint32_t e = c.find_edge(k.a, k.b);
    if (e != kNoIndex) c.edge_sharpness[e] = k.s;
  }
  c.vertex_sharpness.assign(c.vertex_count, 0.0f);
  c.vertex_corner.assign(c.vertex_count, 0);
  for (uint32_t v = 0; v < nv; ++v) {
    c.vertex_sharpness[v] = decay(p.vertex_sharpness[v]);
    c.vertex_corner[v] = p.vertex_corner[v];
  }
}

}  // namespace slv::algo::subdiv
