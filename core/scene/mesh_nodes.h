// The mesh family (seed chapter "Mesh Nodes"): mesh, convexhull, terrain,
// generalface, subdivision, offset, dual, mirror. Each node lives in its own file
// (mesh_node.cpp, container_nodes.cpp, ...) over the algorithms in core/nodes/.
#pragma once

#include "scene/node_factory.h"

namespace slv::scene {

// The factory for a mesh-family keyword, or nullptr.
NodeFactory find_mesh_node_factory(std::string_view keyword);

}  // namespace slv::scene
