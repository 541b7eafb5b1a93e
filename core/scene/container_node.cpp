#include "scene/container_node.h"

#include <chrono>

#include "scene/fields.h"
#include "scene/mesh_output.h"
#include "scene/object_node.h"

namespace slv::scene {

ContainerNode::ContainerNode(NodeKind kind, const slf::Statement& st, Diagnostics& d)
    : GeometryNode(kind, st.keyword, st.id, st.loc) {
  read_common_fields(st, common);
  instances.read_children(st, d);
  drawcontrols = read_scalar(st, "drawcontrols", 0.0);
  mergeepsilon = read_scalar(st, "mergeepsilon", 0.0);
}

void ContainerNode::collect_slots(SlotTable& t) {
  GeometryNode::collect_slots(t);
  instances.collect_slots(t);
  t.add(&drawcontrols);
  t.add(&mergeepsilon);
  extra_slots(t);
}

void ContainerNode::resolve(Scene& s, Diagnostics& d) {
  instances.resolve(s, what(), d);
  tsig_ = 0;  // targets may have changed: merge again
}

void ContainerNode::merge(RefreshContext& ctx) {
  pieces_.clear();
  for (const MergeInputPiece& g : gathered_) {
    nodes::MergePiece p;
    p.soup = &g.node->output().facets;
    p.transform = g.transform;
    p.origin = g.origin;
    pieces_.push_back(p);
  }
  merge_ = nodes::merge_pieces(pieces_, mergeepsilon.number, control_);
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

void ContainerNode::publish(bool topology_changed) {
  const qe::Mesh* r = result_mesh();
  static const qe::Mesh empty;
  const qe::Mesh& m = r ? *r : empty;
  publisher_.publish(m, out_, stats_, topology_changed);
  // Boundary edges of the merged control mesh, drawn red over everything.
  if (needs_closed()) set_overlay(out_.overlays, boundary_overlay(control_));
  if (drawcontrols.as_bool())
    set_overlay(out_.overlays, wire_overlay(control_, OverlayKind::ControlMesh, glm::vec4(1.0f, 0.9f, 0.1f, 1.0f), 1.5f));
  else
    clear_overlay(out_.overlays, OverlayKind::ControlMesh);
  drew_controls_ = drawcontrols.as_bool();
  // Closed-mesh nodes report what the merge left open; the others their result's.
  if (needs_closed()) stats_.boundary_edges = merge_.boundary_edges();
}

void ContainerNode::refresh(RefreshContext& ctx) {
  auto t0 = std::chrono::steady_clock::now();
  uint64_t tsig = 0, gsig = 0;
  gather_pieces(ctx, instances, gathered_, tsig, gsig);
  tsig = mix(tsig, static_cast<uint64_t>(mergeepsilon.version));
  uint64_t tp = topology_params(), gp = geometry_params();
  bool topo = false, geom = false;
  if (tsig != tsig_) {
    merge(ctx);
    topo = true;
  } else if (gsig != gsig_) {
    for (size_t i = 0; i < pieces_.size() && i < gathered_.size(); ++i) pieces_[i].transform = gathered_[i].transform;
    nodes::update_merged_positions(pieces_, merge_, control_);
    geom = true;
  }
  if (tp != tparams_) topo = true;
  if (gp != gparams_) geom = true;
  tsig_ = tsig;
  gsig_ = gsig;
  tparams_ = tp;
  gparams_ = gp;
  bool result_topology_changed = false;
  if (topo) {
    evaluate_topology(ctx);
    ++stats_.topology_builds;
    result_topology_changed = true;
  } else if (geom) {
    result_topology_changed = evaluate_geometry(ctx);
    if (result_topology_changed) ++stats_.topology_builds;
    else ++stats_.geometry_updates;
  }
  if (topo || geom) {
    publish(result_topology_changed);
    stats_.eval_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  } else if (drawcontrols.as_bool() != drew_controls_) {
    publish(false);
  }
}

}  // namespace slv::scene
