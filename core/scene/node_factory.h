// statement kind -> node constructor. Every entry names a declared statement kind
// (slf/schema.cpp): the table is checked against the declarations when first used,
// and a keyword that is declared nowhere cannot be registered. Declared kinds that no
// node implements yet (`implemented = false`) become UnsupportedNodes.
#pragma once

#include <memory>
#include <string_view>

#include "scene/node.h"
#include "slf/ast.h"

namespace slv::scene {

using NodeFactory = std::unique_ptr<Node> (*)(const slf::Statement&, Diagnostics&);

// nullptr for keywords that are not nodes (instance, the mesh's children) or unknown.
NodeFactory find_node_factory(std::string_view keyword);

// The keywords with a factory of their own (not UnsupportedNode), for the tests.
std::vector<std::string_view> implemented_node_keywords();

}  // namespace slv::scene
