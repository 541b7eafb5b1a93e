// keyword -> node constructor. Each node family adds one line to the table in
// node_factory.cpp; statements the schema parses but no node implements yet become
// UnsupportedNodes (a warning, nothing drawn, instancing them is not an error).
#pragma once

#include <memory>
#include <string_view>

#include "scene/node.h"
#include "slf/ast.h"

namespace slv::scene {

using NodeFactory = std::unique_ptr<Node> (*)(const slf::Statement&, Diagnostics&);

// nullptr for keywords that are not nodes (e.g. tclinit) or unknown.
NodeFactory find_node_factory(std::string_view keyword);

class UnsupportedNode : public GeometryNode {
 public:
  UnsupportedNode(const slf::Statement& st, Diagnostics& d);
  void refresh(RefreshContext&) override {}
};

}  // namespace slv::scene
