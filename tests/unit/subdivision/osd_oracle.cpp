#include "osd_oracle.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>

#include <glm/geometric.hpp>

namespace slv::test {

namespace {
using namespace OpenSubdiv;

// A primvar with OpenSubdiv's interface; W is the weight type the refiner passes.
template <class W>
struct OsdVertexT {
  double p[3];
  void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
  void AddWithWeight(const OsdVertexT& s, W w) {
    p[0] += w * s.p[0];
    p[1] += w * s.p[1];
    p[2] += w * s.p[2];
  }
};
using OsdVertex = OsdVertexT<float>;    // PrimvarRefiner (float weights), as applications use it
using OsdVertexD = OsdVertexT<double>;  // PrimvarRefinerReal<double>, for the limit tangents
}  // namespace

namespace {
// A uniformly refined OpenSubdiv refiner for the soup (tags and corners included).
Far::TopologyRefiner* make_refiner(const qe::PolygonSoup& soup, OsdScheme scheme, int level, OsdBoundary boundary) {
  std::vector<int> counts, indices;
  for (size_t f = 0; f < soup.facet_count(); ++f) {
    counts.push_back(int(soup.facet_start[f + 1] - soup.facet_start[f]));
    for (uint32_t k = soup.facet_start[f]; k < soup.facet_start[f + 1]; ++k) indices.push_back(int(soup.facet_vertices[k]));
  }
  std::vector<int> crease_pairs;
  std::vector<float> crease_weights;
  for (const auto& t : soup.edge_tags) {
    if (t.sharpness <= 0.0f) continue;
    crease_pairs.push_back(int(t.v0));
    crease_pairs.push_back(int(t.v1));
    crease_weights.push_back(std::min(t.sharpness, 10.0f));
  }
  std::vector<int> corners;
  std::vector<float> corner_weights;
  for (size_t v = 0; v < soup.positions.size(); ++v) {
    float s = v < soup.vertex_sharpness.size() ? soup.vertex_sharpness[v] : 0.0f;
    if (v < soup.vertex_corner.size() && soup.vertex_corner[v]) s = 10.0f;
    if (s > 0.0f) {
      corners.push_back(int(v));
      corner_weights.push_back(s);
    }
  }
  Far::TopologyDescriptor desc;
  desc.numVertices = int(soup.positions.size());
  desc.numFaces = int(counts.size());
  desc.numVertsPerFace = counts.data();
  desc.vertIndicesPerFace = indices.data();
  desc.numCreases = int(crease_weights.size());
  desc.creaseVertexIndexPairs = crease_pairs.data();
  desc.creaseWeights = crease_weights.data();
  desc.numCorners = int(corners.size());
  desc.cornerVertexIndices = corners.data();
  desc.cornerWeights = corner_weights.data();

  Sdc::Options opt;
  opt.SetVtxBoundaryInterpolation(boundary == OsdBoundary::None       ? Sdc::Options::VTX_BOUNDARY_NONE
                                  : boundary == OsdBoundary::EdgeOnly ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                                                      : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  Far::TopologyRefiner* refiner = Factory::Create(
      desc, Factory::Options(scheme == OsdScheme::Catmark ? Sdc::SCHEME_CATMARK : Sdc::SCHEME_LOOP, opt));
  Far::TopologyRefiner::UniformOptions uniform(level);
  uniform.fullTopologyInLastLevel = true;  // Limit() needs the last level's incidence
  refiner->RefineUniform(uniform);
  return refiner;
}

// Refined positions of every level in one buffer (level l after level l - 1's).
template <class Refiner, class V>
V* interpolate(const Far::TopologyRefiner& refiner, const qe::PolygonSoup& soup, int level, std::vector<V>& buf) {
  buf.assign(refiner.GetNumVerticesTotal(), V{});
  for (size_t v = 0; v < soup.positions.size(); ++v)
    for (int c = 0; c < 3; ++c) buf[v].p[c] = soup.positions[v][c];
  Refiner primvar(refiner);
  V* src = buf.data();
  for (int l = 1; l <= level; ++l) {
    V* dst = src + refiner.GetLevel(l - 1).GetNumVertices();
    primvar.Interpolate(l, src, dst);
    src = dst;
  }
  return src;
}

}  // namespace

std::vector<glm::dvec3> osd_refine(const qe::PolygonSoup& soup, OsdScheme scheme, int level, OsdBoundary boundary,
                                   size_t* face_count) {
  Far::TopologyRefiner* refiner = make_refiner(soup, scheme, level, boundary);
  std::vector<OsdVertex> buf;
  const OsdVertex* src = interpolate<Far::PrimvarRefiner>(*refiner, soup, level, buf);
  const int n = refiner->GetLevel(level).GetNumVertices();
  if (face_count) *face_count = size_t(refiner->GetLevel(level).GetNumFaces());
  std::vector<glm::dvec3> out(n);
  for (int i = 0; i < n; ++i) out[i] = {src[i].p[0], src[i].p[1], src[i].p[2]};
  delete refiner;
  return out;
}

OsdLimitNormals osd_limit_normals(const qe::PolygonSoup& soup, OsdScheme scheme, int level, OsdBoundary boundary) {
  Far::TopologyRefiner* refiner = make_refiner(soup, scheme, level, boundary);
  std::vector<OsdVertexD> buf;
  using Refiner = Far::PrimvarRefinerReal<double>;
  const OsdVertexD* src = interpolate<Refiner>(*refiner, soup, level, buf);
  const Far::TopologyLevel& last = refiner->GetLevel(level);
  const int n = last.GetNumVertices();
  std::vector<OsdVertexD> pos(n), t1(n), t2(n);
  Refiner(*refiner).Limit(src, pos, t1, t2);
  OsdLimitNormals out;
  out.position.resize(n);
  out.normal.resize(n);
  out.rule.resize(n);
  out.boundary.resize(n);
  for (int i = 0; i < n; ++i) {
    out.position[i] = {src[i].p[0], src[i].p[1], src[i].p[2]};
    const glm::dvec3 a(t1[i].p[0], t1[i].p[1], t1[i].p[2]), b(t2[i].p[0], t2[i].p[1], t2[i].p[2]);
    const glm::dvec3 c = glm::cross(a, b);
    const double l = glm::length(c);
    out.normal[i] = l > 0 ? c / l : glm::dvec3(0.0);
    const Sdc::Crease::Rule r = last.GetVertexRule(i);
    out.rule[i] = r == Sdc::Crease::RULE_SMOOTH ? OsdLimitNormals::Smooth
                  : r == Sdc::Crease::RULE_DART ? OsdLimitNormals::Dart
                  : r == Sdc::Crease::RULE_CREASE ? OsdLimitNormals::Crease
                                                  : OsdLimitNormals::Corner;
    out.boundary[i] = last.IsVertexBoundary(i);
  }
  delete refiner;
  return out;
}

}  // namespace slv::test
