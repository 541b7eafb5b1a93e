// Loop 1987, in OpenSubdiv's form (Sdc::Scheme<SCHEME_LOOP>). Smooth edge:
// 3/8 (a + b) + 1/8 (c + d), c and d opposite the edge. Smooth vertex of valence n:
// (1 - n beta) v + beta sum(e_j) with Loop's own beta = (5/8 - (3/8 + cos(2 pi/n)/4)^2)/n
// (not Warren's 3/(8n)). Crease: midpoint and 3/4 v + 1/8 (a + b).
#include <cmath>
#include <numbers>

#include "algorithms/subdivision/primal_scheme.h"

namespace slv::algo::subdiv {

namespace {

class Loop final : public InlineRunScheme<Loop> {
 public:
  Split split() const override { return Split::Triangle; }
  bool interpolating() const override { return false; }

  void edge_smooth(const Level& p, uint32_t e, RowWriter& w) const override {
    w.push(p.edge_verts[2 * e], 0.375);  // four distinct vertices: no search
    w.push(p.edge_verts[2 * e + 1], 0.375);
    for (int s = 0; s < 2; ++s) {
      const uint32_t f = p.edge_faces[2 * e + s];
      const uint32_t c = p.corner_of_edge(f, e), b = p.face_begin[f];
      w.push(p.face_verts[b + (c - b + 2) % 3], 0.125);  // the corner opposite e
    }
  }
  void edge_crease(const Level& p, uint32_t e, RowWriter& w) const override { crease_midpoint(p, e, w); }

  static double beta(uint32_t n) {
    if (n == 6) return 1.0 / 16.0;
    const double t = 0.375 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
    return (0.625 - t * t) / n;
  }
  void vertex_smooth(const Level& p, uint32_t v, RowWriter& w) const override {
    const uint32_t n = p.valence(v);
    const double beta = Loop::beta(n);
    w.push(v, 1.0 - n * beta);  // distinct neighbours: no search
    for (uint32_t k = p.vedge_begin[v]; k < p.vedge_begin[v + 1]; ++k) w.push(p.other_vertex(p.vedges[k], v), beta);
  }
  void vertex_crease(const Level& p, uint32_t v, uint32_t e0, uint32_t e1, RowWriter& w) const override {
    crease_vertex_cubic(p, v, e0, e1, w);
  }

  // Direct evaluation (PrimalScheme::evaluate_direct). An edge point's two opposite
  // corners are added face by face, reading the faces in order, where its row finds
  // each through the face's corners; a vertex point's neighbours are summed while the
  // edges are read in order (in dst[v] itself), where its row gathers its ring. The
  // sharp and boundary child vertices get these sums too, then their rows' points.
  bool direct_form() const override { return true; }
  void evaluate_direct(const Level& p, const glm::dvec3* src, glm::dvec3* dst,
                       std::vector<uint32_t>& others) const override {
    const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
    if (p.uniform_face_size != 3) {  // every Loop level is all triangles; else: rows
      PrimalScheme::evaluate_direct(p, src, dst, others);
      return;
    }
    glm::dvec3* ep = dst + nv;
    for (uint32_t v = 0; v < nv; ++v) dst[v] = glm::dvec3(0.0);  // sum of the neighbours
    const size_t edges_before = others.size();
    for (uint32_t e = 0; e < ne; ++e) {
      const uint32_t* v = &p.edge_verts[2 * size_t(e)];
      const glm::dvec3 a = src[v[0]], b = src[v[1]];
      dst[v[0]] += b;
      dst[v[1]] += a;
      ep[e] = 0.375 * (a + b);
      if (p.edge_sharpness[e] != 0.0f || p.edge_faces[2 * size_t(e) + 1] == kNoIndex) others.push_back(nv + e);
    }
    for (uint32_t f = 0; f < nf; ++f) {
      const uint32_t* fv = &p.face_verts[3 * size_t(f)];
      const uint32_t* fe = &p.face_edges[3 * size_t(f)];
      ep[fe[0]] += 0.125 * src[fv[2]];
      ep[fe[1]] += 0.125 * src[fv[0]];
      ep[fe[2]] += 0.125 * src[fv[1]];
    }
    const bool sharp_edges = others.size() > edges_before;
    double betas[16];
    for (uint32_t n = 0; n < 16; ++n) betas[n] = n ? beta(n) : 0.0;
    for (uint32_t v = 0; v < nv; ++v) {
      const uint32_t n = p.valence(v);
      bool smooth = n > 0 && p.vface_count(v) != 0 && p.vertex_sharpness[v] == 0.0f;
      for (uint32_t k = p.vedge_begin[v]; sharp_edges && smooth && k < p.vedge_begin[v + 1]; ++k)
        smooth = p.edge_sharpness[p.vedges[k]] == 0.0f;
      if (!smooth) {
        others.push_back(v);
        continue;
      }
      const double b = n < 16 ? betas[n] : beta(n);
      dst[v] = (1.0 - n * b) * src[v] + b * dst[v];
    }
  }

  // vertex_smooth and edge_smooth as fixed rows, same weights (InlineRunScheme's rules;
  // a triangle split has no face points).
  static bool vertex_row(const Level& p, uint32_t v, RowWriter& w) {
    // Smooth (no sharp vertex or incident edge; boundary edges are infinitely sharp, so
    // v is interior), checked while the row is gathered (one pass over the edges).
    const uint32_t n = p.valence(v);
    if (n + 1 >= RowWriter::kMaxFixed || n == 0 || p.vertex_sharpness[v] != 0.0f || p.vface_count(v) == 0) return false;
    uint32_t* row = w.fixed_begin(n + 1);
    row[0] = v;
    const uint32_t eb = p.vedge_begin[v];
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t e = p.vedges[eb + i];
      if (p.edge_sharpness[e] != 0.0f) return false;
      row[1 + i] = p.other_vertex(e, v);
    }
    w.fixed_end(kVertexRow, n + 1, [n](double* x) {
      const double b = beta(n);
      x[0] = 1.0 - n * b;
      for (uint32_t i = 0; i < n; ++i) x[1 + i] = b;
    });
    return true;
  }
  static bool edge_row(const Level& p, uint32_t e, RowWriter& w) {
    const uint32_t f0 = p.edge_faces[2 * e], f1 = p.edge_faces[2 * e + 1];
    if (p.edge_sharpness[e] != 0.0f || f1 == kNoIndex) return false;
    uint32_t* row = w.fixed_begin(4);
    row[0] = p.edge_verts[2 * e];
    row[1] = p.edge_verts[2 * e + 1];
    uint32_t m = 2;
    // Every Loop level is all triangles (control_level triangulates): face f starts at
    // 3f, which spares a random read per face.
    const bool triangles = p.uniform_face_size == 3;
    for (uint32_t f : {f0, f1}) {
      const uint32_t b = triangles ? 3 * f : p.face_begin[f];
      const uint32_t* fe = &p.face_edges[b];
      const uint32_t c = fe[0] == e ? 0 : fe[1] == e ? 1 : 2;
      row[m++] = p.face_verts[b + (c + 2) % 3];  // the corner opposite e
    }
    w.fixed_end(kEdgeRow, 4, [](double* x) {
      x[0] = x[1] = 0.375;
      x[2] = x[3] = 0.125;
    });
    return true;
  }
};

}  // namespace

std::unique_ptr<PrimalScheme> make_loop() { return std::make_unique<Loop>(); }

}  // namespace slv::algo::subdiv
