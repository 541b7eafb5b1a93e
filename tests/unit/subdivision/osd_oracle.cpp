#include "osd_oracle.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>

namespace slv::test {

namespace {
using namespace OpenSubdiv;

struct OsdVertex {
  double p[3];
  void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
  void AddWithWeight(const OsdVertex& s, float w) {
    p[0] += w * s.p[0];
    p[1] += w * s.p[1];
    p[2] += w * s.p[2];
  }
};
}  // namespace

std::vector<glm::dvec3> osd_refine(const qe::PolygonSoup& soup, OsdScheme scheme, int level, OsdBoundary boundary,
                                   size_t* face_count) {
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
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(level));

  std::vector<OsdVertex> buf(refiner->GetNumVerticesTotal());
  for (size_t v = 0; v < soup.positions.size(); ++v)
    for (int c = 0; c < 3; ++c) buf[v].p[c] = soup.positions[v][c];
  Far::PrimvarRefiner primvar(*refiner);
  OsdVertex* src = buf.data();
  for (int l = 1; l <= level; ++l) {
    OsdVertex* dst = src + refiner->GetLevel(l - 1).GetNumVertices();
    primvar.Interpolate(l, src, dst);
    src = dst;
  }
  const int n = refiner->GetLevel(level).GetNumVertices();
  if (face_count) *face_count = size_t(refiner->GetLevel(level).GetNumFaces());
  std::vector<glm::dvec3> out(n);
  for (int i = 0; i < n; ++i) out[i] = {src[i].p[0], src[i].p[1], src[i].p[2]};
  delete refiner;
  return out;
}

}  // namespace slv::test
