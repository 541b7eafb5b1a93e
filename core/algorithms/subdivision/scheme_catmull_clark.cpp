// Catmull and Clark 1978, in OpenSubdiv's form (Sdc::Scheme<SCHEME_CATMARK>).
// Face point: the centroid. Smooth edge: (a + b + F0 + F1) / 4. Smooth vertex of
// valence n: (n-2)/n v + 1/n^2 sum(e_j) + 1/n^2 sum(F_j). Crease: midpoint and
// 3/4 v + 1/8 (a + b). Face points are expanded into their parents here, so a level's
// rows depend only on the level above (no ordering inside a level, trivially split
// between threads).
#include "algorithms/subdivision/primal_scheme.h"

namespace slv::algo::subdiv {

namespace {

void add_face_point(const Level& p, uint32_t f, double weight, RowWriter& w) {
  const uint32_t b = p.face_begin[f], n = p.face_size(f);
  const double each = weight / n;
  for (uint32_t k = 0; k < n; ++k) w.add(p.face_verts[b + k], each);
}

// Interior vertex whose faces are all quads (n faces for n edges).
bool all_quads(const Level& p, uint32_t v) {
  if (p.vface_count(v) != p.valence(v)) return false;
  for (uint32_t k = p.vface_begin[v]; k < p.vface_begin[v + 1]; ++k)
    if (p.face_size(p.vfaces[k]) != 4) return false;
  return true;
}

// Every level after the first is all quads: face f then starts at 4f and has four
// corners, which spares the random reads of face_begin in the rows below.
inline bool all_quad_level(const Level& p) { return p.uniform_face_size == 4; }

class CatmullClark final : public InlineRunScheme<CatmullClark> {
 public:
  Split split() const override { return Split::Quad; }
  bool interpolating() const override { return false; }

  void face_point(const Level& p, uint32_t f, RowWriter& w) const override {
    const uint32_t b = p.face_begin[f], n = p.face_size(f);
    for (uint32_t k = 0; k < n; ++k) w.push(p.face_verts[b + k], 1.0 / n);  // distinct corners
  }

  void edge_smooth(const Level& p, uint32_t e, RowWriter& w) const override {
    const uint32_t f0 = p.edge_faces[2 * e], f1 = p.edge_faces[2 * e + 1];
    if (p.face_size(f0) == 4 && p.face_size(f1) == 4) {
      // Two quads, expanded: 3/8 per end, 1/16 for each of the other four corners.
      w.push(p.edge_verts[2 * e], 0.375);
      w.push(p.edge_verts[2 * e + 1], 0.375);
      for (uint32_t f : {f0, f1}) {
        const uint32_t c = p.corner_of_edge(f, e), b = p.face_begin[f];
        w.push(p.face_verts[b + (c - b + 2) % 4], 0.0625);
        w.push(p.face_verts[b + (c - b + 3) % 4], 0.0625);
      }
      return;
    }
    w.add(p.edge_verts[2 * e], 0.25);
    w.add(p.edge_verts[2 * e + 1], 0.25);
    add_face_point(p, p.edge_faces[2 * e], 0.25, w);
    add_face_point(p, p.edge_faces[2 * e + 1], 0.25, w);
  }
  void edge_crease(const Level& p, uint32_t e, RowWriter& w) const override { crease_midpoint(p, e, w); }

  void vertex_smooth(const Level& p, uint32_t v, RowWriter& w) const override {
    const uint32_t n = p.valence(v);
    const double inv2 = 1.0 / (double(n) * n);
    if (all_quads(p, v)) {
      // Expanded without searching: v, its n edge neighbours (each also in two face
      // points), and the diagonal corner of each quad.
      w.push(v, double(n - 2) / n + n * inv2 * 0.25);
      for (uint32_t k = p.vedge_begin[v]; k < p.vedge_begin[v + 1]; ++k)
        w.push(p.other_vertex(p.vedges[k], v), inv2 * 1.5);
      for (uint32_t k = p.vface_begin[v]; k < p.vface_begin[v + 1]; ++k) {
        const uint32_t f = p.vfaces[k], b = p.face_begin[f];
        uint32_t c = b;
        while (p.face_verts[c] != v) ++c;
        w.push(p.face_verts[b + (c - b + 2) % 4], inv2 * 0.25);
      }
      return;
    }
    w.add(v, double(n - 2) / n);
    for (uint32_t k = p.vedge_begin[v]; k < p.vedge_begin[v + 1]; ++k) w.add(p.other_vertex(p.vedges[k], v), inv2);
    for (uint32_t k = p.vface_begin[v]; k < p.vface_begin[v + 1]; ++k) add_face_point(p, p.vfaces[k], inv2, w);
  }
  void vertex_crease(const Level& p, uint32_t v, uint32_t e0, uint32_t e1, RowWriter& w) const override {
    crease_vertex_cubic(p, v, e0, e1, w);
  }

  bool direct_form() const override { return true; }
  // Face points, then edge points from them; each vertex point is summed while the
  // faces and edges are read in order (its ring is never gathered), in dst[v] itself.
  void evaluate_direct(const Level& p, const glm::dvec3* src, glm::dvec3* dst,
                       std::vector<uint32_t>& others) const override {
    const uint32_t nv = p.vertex_count, nf = p.face_count(), ne = p.edge_count();
    glm::dvec3* fp = dst + nv;  // face points: child vertices nv .. nv + nf - 1
    glm::dvec3* ep = fp + nf;   // then the edge points
    for (uint32_t v = 0; v < nv; ++v) dst[v] = glm::dvec3(0.0);  // sum of face points + neighbours
    if (all_quad_level(p)) {
      for (uint32_t f = 0; f < nf; ++f) {
        const uint32_t* v = &p.face_verts[4 * size_t(f)];
        const glm::dvec3 c = 0.25 * (src[v[0]] + src[v[1]] + src[v[2]] + src[v[3]]);
        fp[f] = c;
        for (int k = 0; k < 4; ++k) dst[v[k]] += c;
      }
    } else {
      for (uint32_t f = 0; f < nf; ++f) {
        const uint32_t b = p.face_begin[f], e = p.face_begin[f + 1];
        glm::dvec3 sum(0.0);
        for (uint32_t k = b; k < e; ++k) sum += src[p.face_verts[k]];
        const glm::dvec3 c = sum / double(e - b);
        fp[f] = c;
        for (uint32_t k = b; k < e; ++k) dst[p.face_verts[k]] += c;
      }
    }
    // Smooth edge: (a + b + F0 + F1) / 4, with the face points just made.
    const size_t edges_before = others.size();
    for (uint32_t e = 0; e < ne; ++e) {
      const uint32_t* v = &p.edge_verts[2 * size_t(e)];
      const uint32_t* f = &p.edge_faces[2 * size_t(e)];
      const glm::dvec3 a = src[v[0]], b = src[v[1]];
      dst[v[0]] += b;
      dst[v[1]] += a;
      if (p.edge_sharpness[e] != 0.0f || f[1] == kNoIndex) others.push_back(nv + nf + e);
      else ep[e] = 0.25 * (a + b + fp[f[0]] + fp[f[1]]);
    }
    // Smooth vertex of valence n: (n-2)/n v + 1/n^2 (sum of its face points + sum of its
    // neighbours). Smooth means no sharpness at v or its edges, and interior (n faces):
    // its rule is the smooth one at this level and the next; the others' sums are
    // replaced by their rows. (A level without sharp or boundary edges, as most are,
    // spares reading each edge's sharpness again.)
    const bool sharp_edges = others.size() > edges_before;  // the edge loop met one
    for (uint32_t v = 0; v < nv; ++v) {
      const uint32_t n = p.valence(v);
      bool smooth = n > 0 && p.vface_count(v) == n && p.vertex_sharpness[v] == 0.0f;
      for (uint32_t k = p.vedge_begin[v]; sharp_edges && smooth && k < p.vedge_begin[v + 1]; ++k)
        smooth = p.edge_sharpness[p.vedges[k]] == 0.0f;
      if (smooth) dst[v] = (double(n - 2) / n) * src[v] + (1.0 / (double(n) * n)) * dst[v];
      else others.push_back(v);
    }
  }

  // The expanded rows above (vertex_smooth's all-quads case, edge_smooth's two-quads
  // case, face_point), with the same weights, as fixed rows (InlineRunScheme's rules).
  static bool vertex_row(const Level& p, uint32_t v, RowWriter& w) {
    // Smooth (no sharp vertex or incident edge; boundary edges are infinitely sharp, so
    // v is interior) with all faces quads, checked while the row is gathered (one pass).
    const uint32_t n = p.valence(v);
    if (2 * n + 1 >= RowWriter::kMaxFixed || p.vertex_sharpness[v] != 0.0f || p.vface_count(v) != n || n == 0)
      return false;
    uint32_t* row = w.fixed_begin(2 * n + 1);
    row[0] = v;
    const uint32_t eb = p.vedge_begin[v], fb = p.vface_begin[v];
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t e = p.vedges[eb + i];
      if (p.edge_sharpness[e] != 0.0f) return false;
      row[1 + i] = p.other_vertex(e, v);
    }
    const bool quads = all_quad_level(p);
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t f = p.vfaces[fb + i], b = quads ? 4 * f : p.face_begin[f];
      if (!quads && p.face_begin[f + 1] - b != 4) return false;
      const uint32_t* fv = &p.face_verts[b];
      const uint32_t c = fv[0] == v ? 0 : fv[1] == v ? 1 : fv[2] == v ? 2 : 3;
      row[1 + n + i] = fv[(c + 2) & 3];
    }
    w.fixed_end(kVertexRow, 2 * n + 1, [n](double* x) {
      const double inv2 = 1.0 / (double(n) * n);
      x[0] = double(n - 2) / n + n * inv2 * 0.25;
      for (uint32_t i = 0; i < n; ++i) x[1 + i] = inv2 * 1.5;
      for (uint32_t i = 0; i < n; ++i) x[1 + n + i] = inv2 * 0.25;
    });
    return true;
  }
  static bool edge_row(const Level& p, uint32_t e, RowWriter& w) {
    const uint32_t f0 = p.edge_faces[2 * e], f1 = p.edge_faces[2 * e + 1];
    const bool quads = all_quad_level(p);
    if (p.edge_sharpness[e] != 0.0f || f1 == kNoIndex) return false;
    if (!quads && (p.face_size(f0) != 4 || p.face_size(f1) != 4)) return false;
    uint32_t* row = w.fixed_begin(6);
    row[0] = p.edge_verts[2 * e];
    row[1] = p.edge_verts[2 * e + 1];
    uint32_t m = 2;
    for (uint32_t f : {f0, f1}) {
      const uint32_t b = quads ? 4 * f : p.face_begin[f];
      const uint32_t* fe = &p.face_edges[b];
      const uint32_t c = fe[0] == e ? 0 : fe[1] == e ? 1 : fe[2] == e ? 2 : 3;
      row[m++] = p.face_verts[b + ((c + 2) & 3)];
      row[m++] = p.face_verts[b + ((c + 3) & 3)];
    }
    w.fixed_end(kEdgeRow, 6, [](double* x) {
      x[0] = x[1] = 0.375;
      x[2] = x[3] = x[4] = x[5] = 0.0625;
    });
    return true;
  }
  static bool face_row(const Level& p, uint32_t f, RowWriter& w) {
    const uint32_t n = p.face_size(f);
    if (n >= RowWriter::kMaxFixed) return false;
    w.fixed_row(kFaceRow, &p.face_verts[p.face_begin[f]], n, [n](double* x) {
      for (uint32_t i = 0; i < n; ++i) x[i] = 1.0 / n;
    });
    return true;
  }
};

}  // namespace

std::unique_ptr<PrimalScheme> make_catmull_clark() { return std::make_unique<CatmullClark>(); }

}  // namespace slv::algo::subdiv
