#include "scene/node_factory.h"

#include <stdexcept>
#include <string>

#include "scene/nodes/beziercurve.h"
#include "scene/nodes/bsplinecurve.h"
#include "scene/nodes/camera.h"
#include "scene/nodes/controlpoint.h"
#include "scene/nodes/convexhull.h"
#include "scene/nodes/crosssection.h"
#include "scene/nodes/dual.h"
#include "scene/nodes/face.h"
#include "scene/nodes/generalface.h"
#include "scene/nodes/group.h"
#include "scene/nodes/light.h"
#include "scene/nodes/mesh.h"
#include "scene/nodes/mirror.h"
#include "scene/nodes/object.h"
#include "scene/nodes/offset.h"
#include "scene/nodes/point.h"
#include "scene/nodes/primitives.h"
#include "scene/nodes/polyline.h"
#include "scene/nodes/render.h"
#include "scene/nodes/subdivision.h"
#include "scene/nodes/surface.h"
#include "scene/nodes/sweep.h"
#include "scene/nodes/terrain.h"
#include "scene/nodes/unsupported.h"
#include "scene/nodes/viewport.h"
#include "scene/nodes/window.h"
#include "slf/schema.h"

namespace slv::scene {

namespace {
template <class T>
std::unique_ptr<Node> make(const slf::Statement& st, Diagnostics& d) {
  return std::make_unique<T>(st, d);
}

struct Entry {
  std::string_view keyword;
  NodeFactory factory;
};

// One line per implemented statement kind.
constexpr Entry kFactories[] = {
    {"surface", make<SurfaceNode>},       {"point", make<PointNode>},
    {"face", make<FaceNode>},             {"object", make<ObjectNode>},
    {"group", make<GroupNode>},           {"arealight", make<GroupNode>},
    {"camera", make<CameraNode>},         {"light", make<LightNode>},
    {"window", make<WindowNode>},         {"viewport", make<ViewportNode>},
    {"render", make<RenderNode>},
    // The mesh family (seed chapter "Mesh Nodes").
    {"mesh", make<MeshNode>},             {"convexhull", make<ConvexHullNode>},
    {"terrain", make<TerrainNode>},       {"generalface", make<GeneralFaceNode>},
    {"subdivision", make<SubdivisionNode>}, {"offset", make<OffsetNode>},
    {"dual", make<DualNode>},             {"mirror", make<MirrorNode>},
    // The parametric primitives (spec 3.6).
    {"sphere", make<SphereNode>},         {"cylinder", make<CylinderNode>},
    {"cone", make<ConeNode>},             {"disk", make<DiskNode>},
    {"ring", make<RingNode>},             {"torus", make<TorusNode>},
    // Curves (spec 3.18).
    {"controlpoint", make<ControlPointNode>}, {"polyline", make<PolylineNode>},
    {"bsplinecurve", make<BSplineCurveNode>}, {"beziercurve", make<BezierCurveNode>},
    // Sweeps (spec 3.18).
    {"crosssection", make<CrossSectionNode>}, {"sweep", make<SweepNode>},
};

// Checks the table against the declarations once: every entry must be a declared,
// implemented top-level statement kind.
const std::span<const Entry> checked_factories() {
  static const bool checked = [] {
    for (const Entry& e : kFactories) {
      const slf::StatementSpec* spec = slf::find_statement(e.keyword);
      if (!spec || !spec->top_level || !spec->implemented)
        throw std::logic_error("node factory: '" + std::string(e.keyword) +
                               "' is not a declared, implemented statement kind (slf/schema.cpp)");
    }
    return true;
  }();
  (void)checked;
  return kFactories;
}
}  // namespace

NodeFactory find_node_factory(std::string_view keyword) {
  for (const Entry& e : checked_factories())
    if (e.keyword == keyword) return e.factory;
  const slf::StatementSpec* spec = slf::find_statement(keyword);
  if (spec && spec->top_level && !spec->implemented) return make<UnsupportedNode>;
  return nullptr;
}

std::vector<std::string_view> implemented_node_keywords() {
  std::vector<std::string_view> out;
  for (const Entry& e : checked_factories()) out.push_back(e.keyword);
  return out;
}

}  // namespace slv::scene
