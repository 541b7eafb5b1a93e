#include "scene/node_factory.h"

#include <string>

#include "scene/basic_nodes.h"
#include "scene/group_node.h"
#include "scene/container_node.h"
#include "scene/mesh_node.h"
#include "scene/point_cloud_nodes.h"
#include "scene/object_node.h"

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

constexpr Entry kFactories[] = {
    {"surface", make<SurfaceNode>},   {"point", make<PointNode>},
    {"face", make<FaceNode>},         {"object", make<ObjectNode>},
    {"group", make<GroupNode>},       {"arealight", make<GroupNode>},
    {"camera", make<CameraNode>},     {"light", make<LightNode>},
    {"window", make<WindowNode>},     {"viewport", make<ViewportNode>},
    {"render", make<RenderNode>},
    // The mesh family (seed chapter "Mesh Nodes").
    {"mesh", make<MeshNode>},               {"convexhull", make_convexhull_node},
    {"terrain", make_terrain_node},          {"generalface", make_generalface_node},
    {"subdivision", make_subdivision_node},  {"offset", make_offset_node},
    {"dual", make_dual_node},               {"mirror", make_mirror_node},
    // Parsed, drawn by a later issue: primitives, curves, sweeps, CSG, fog.
    {"sphere", make<UnsupportedNode>},      {"cylinder", make<UnsupportedNode>},
    {"cone", make<UnsupportedNode>},        {"disk", make<UnsupportedNode>},
    {"ring", make<UnsupportedNode>},        {"torus", make<UnsupportedNode>},
    {"cyclide", make<UnsupportedNode>},     {"bsplinecurve", make<UnsupportedNode>},
    {"beziercurve", make<UnsupportedNode>}, {"polyline", make<UnsupportedNode>},
    {"crosssection", make<UnsupportedNode>},{"controlpoint", make<UnsupportedNode>},
    {"sweep", make<UnsupportedNode>},       {"sweepmorph", make<UnsupportedNode>},
    {"bsplinepatch", make<UnsupportedNode>},{"bezeirpatch", make<UnsupportedNode>},
    {"nurbpatch", make<UnsupportedNode>},   {"union", make<UnsupportedNode>},
    {"difference", make<UnsupportedNode>},  {"intersection", make<UnsupportedNode>},
    {"fog", make<UnsupportedNode>},
};
}  // namespace

NodeFactory find_node_factory(std::string_view keyword) {
  for (const Entry& e : kFactories)
    if (e.keyword == keyword) return e.factory;
  return nullptr;
}

UnsupportedNode::UnsupportedNode(const slf::Statement& st, Diagnostics& d)
    : GeometryNode(NodeKind::Unsupported, st.keyword, st.id, st.loc) {
  if (d.once("unsupported:" + st.keyword))
    d.warning(st.loc, "'" + st.keyword + "' statements are parsed but not yet supported: " +
                          st.keyword + " " + st.id + " draws nothing");
}

}  // namespace slv::scene
