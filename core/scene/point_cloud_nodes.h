// Factories of the nodes over point lists: convexhull, terrain (point_cloud_nodes.cpp)
// and generalface (generalface_node.cpp).
#pragma once

#include <memory>

#include "scene/node.h"
#include "slf/ast.h"

namespace slv::scene {

std::unique_ptr<Node> make_convexhull_node(const slf::Statement& st, Diagnostics& d);
std::unique_ptr<Node> make_terrain_node(const slf::Statement& st, Diagnostics& d);
std::unique_ptr<Node> make_generalface_node(const slf::Statement& st, Diagnostics& d);

}  // namespace slv::scene
