#include "scene/container_node.h"

namespace slv::scene {

ContainerNode::ContainerNode(NodeKind kind, const slf::Statement& st, Diagnostics& d) : GeometryNode(kind, st, d) {
  instances.read_children(st, what(), d);
}

void ContainerNode::collect_slots(SlotTable& t) {
  GeometryNode::collect_slots(t);
  instances.collect_slots(t);
}

void ContainerNode::resolve(Scene& s, Diagnostics& d) {
  instances.resolve(s, what(), d);
  merged_topology_ = 0;  // targets may have changed: merge again
}

void ContainerNode::add_inputs(RefreshContext& ctx, InputSignatures& in) {
  gather_pieces(ctx, instances, gathered_, pieces_topology_, pieces_geometry_);
  // Welding with another epsilon changes the control mesh's connectivity.
  pieces_topology_ = mix(pieces_topology_, fields_.scalar("mergeepsilon").version);
  in.topology = mix(in.topology, pieces_topology_);
  in.geometry = mix(in.geometry, pieces_geometry_);
}

void ContainerNode::merge(RefreshContext& ctx) {
  pieces_.clear();
  for (const MergeInputPiece& g : gathered_) {
    algo::MergePiece p;
    p.soup = &g.node->output().facets;
    p.transform = g.transform;
    p.origin = g.origin;
    pieces_.push_back(p);
  }
  merge_ = algo::merge_pieces(pieces_, fields_.scalar("mergeepsilon").number, control_);
  // Facets without a surface of their own take their instance's.
  if (control_.face_surface.size() < control_.face_count()) control_.face_surface.resize(control_.face_count(), -1);
  for (size_t f = 0; f < merge_.build.face_facet.size() && f < control_.face_count(); ++f) {
    uint32_t sf = merge_.build.face_facet[f];
    if (sf == qe::kNone || sf >= merge_.facet_piece.size()) continue;
    int inherited = gathered_[merge_.facet_piece[sf]].surface;
    if (control_.face_surface[f] < 0 && inherited >= 0) control_.face_surface[f] = inherited;
  }
  std::string summary = merge_.summary();
  if (!summary.empty() && ctx.diags().once(what() + ":merge:" + summary)) {
    // Repairs (non-manifold edges, flipped facets) are always worth a warning.
    if (needs_closed() || !merge_.build.nonmanifold_edges.empty() || !merge_.build.flipped_facets.empty())
      ctx.diags().warning(loc(), what() + ": " + summary);
    else
      ctx.diags().note(loc(), what() + ": " + summary);
  }
  if (pieces_.empty() && ctx.diags().once(what() + ":empty"))
    ctx.diags().warning(loc(), what() + ": instances no geometry, so its result is empty");
}

void ContainerNode::update_control(RefreshContext& ctx) {
  if (pieces_topology_ != merged_topology_) {
    merge(ctx);
  } else if (pieces_geometry_ != merged_geometry_) {
    for (size_t i = 0; i < pieces_.size() && i < gathered_.size(); ++i) pieces_[i].transform = gathered_[i].transform;
    algo::update_merged_positions(pieces_, merge_, control_);
  }
  merged_topology_ = pieces_topology_;
  merged_geometry_ = pieces_geometry_;
}

void ContainerNode::evaluate_topology(RefreshContext& ctx) {
  update_control(ctx);
  rebuild_result(ctx);
}

bool ContainerNode::evaluate_geometry(RefreshContext& ctx) {
  update_control(ctx);
  return update_result(ctx);
}

void ContainerNode::publish(bool topology_changed) {
  const qe::Mesh* r = result_mesh();
  static const qe::Mesh empty;
  publisher_.publish(r ? *r : empty, out_, stats_, topology_changed);
  // Boundary edges where they are on the drawn surface: the result's (a subdivision's
  // refined rim), listed once per topology; the control mesh's while there is no result.
  if (needs_closed()) {
    const qe::Mesh& drawn = r && r->edge_count() > 0 ? *r : control_;
    if (topology_changed || boundary_source_ != &drawn) {
      boundary_edges_ = boundary_edge_list(drawn);
      boundary_source_ = &drawn;
    }
    set_overlay(out_.overlays, boundary_overlay(drawn, boundary_edges_));
  }
  // Closed-mesh nodes report what the merge left open; the others their result's.
  if (needs_closed()) stats_.boundary_edges = merge_.boundary_edges();
}

void ContainerNode::evaluate_view(RefreshContext&) {
  if (fields_.scalar("drawcontrols").as_bool())
    set_overlay(out_.overlays, wire_overlay(control_, OverlayKind::ControlMesh, glm::vec4(1.0f, 0.9f, 0.1f, 1.0f), 1.5f));
  else
    clear_overlay(out_.overlays, OverlayKind::ControlMesh);
}

}  // namespace slv::scene
