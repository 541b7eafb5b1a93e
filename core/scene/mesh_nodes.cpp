#include "scene/mesh_nodes.h"

#include "scene/container_node.h"
#include "scene/mesh_node.h"
#include "scene/point_cloud_nodes.h"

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
constexpr Entry kMeshFactories[] = {
    {"mesh", make<MeshNode>},               {"convexhull", make_convexhull_node},
    {"terrain", make_terrain_node},          {"generalface", make_generalface_node},
    {"subdivision", make_subdivision_node},  {"offset", make_offset_node},
    {"dual", make_dual_node},               {"mirror", make_mirror_node},
};
}  // namespace

NodeFactory find_mesh_node_factory(std::string_view keyword) {
  for (const Entry& e : kMeshFactories)
    if (e.keyword == keyword) return e.factory;
  return nullptr;
}

}  // namespace slv::scene
