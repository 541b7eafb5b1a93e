#include "scene/nodes/unsupported.h"

namespace slv::scene {

UnsupportedNode::UnsupportedNode(const slf::Statement& st, Diagnostics& d)
    : GeometryNode(NodeKind::Unsupported, st, d) {
  if (d.once("unsupported:" + st.keyword))
    d.warning(st.loc, "'" + st.keyword + "' statements are parsed but not yet supported: " + st.keyword + " " +
                          st.id + " draws nothing");
}

}  // namespace slv::scene
