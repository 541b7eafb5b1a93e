#include "scene/mesh_nodes.h"

#include "scene/container_node.h"
#include "scene/mesh_node.h"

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
// Filled in as each node family lands.
constexpr Entry kMeshFactories[] = {
    {"mesh", make<MeshNode>},               {"convexhull", make<UnsupportedNode>},
    {"terrain", make<UnsupportedNode>},     {"generalface", make<UnsupportedNode>},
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
