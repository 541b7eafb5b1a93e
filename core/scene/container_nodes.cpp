// The four container kinds of the seed: subdivision, offset, dual, mirror. Each adds
// only its own evaluation to ContainerNode.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "nodes/container/dual.h"
#include "nodes/container/mirror.h"
#include "nodes/offset/offset.h"
#include "nodes/subdivision/subdivision.h"
#include "scene/container_node.h"
#include "scene/fields.h"

namespace slv::scene {

namespace {

uint64_t value_sig(std::initializer_list<const Slot*> slots) {
  uint64_t h = 17;
  for (const Slot* s : slots) {
    uint64_t bits;
    double v = s->number;
    std::memcpy(&bits, &v, sizeof bits);
    h = mix(h, bits);
  }
  return h;
}

// ---- subdivision ----------------------------------------------------------------------
class SubdivisionNode : public ContainerNode {
 public:
  SubdivisionNode(const slf::Statement& st, Diagnostics& d) : ContainerNode(NodeKind::Subdivision, st, d) {
    type = read_scalar(st, "type", 5.0);  // SLF_SUBDIVISION_CATMULL_CLARK
    subdivisions = read_scalar(st, "subdivisions", 0.0);
    // interpolateboundary: 0 NONE, 1 EDGE_ONLY (default), 2 EDGE_AND_CORNER.
    interpolateboundary = read_scalar(st, "interpolateboundary", 1.0);
    warn_unimplemented(st, {"drawvertices", "drawcurrent", "errormetric", "tolerance", "facetsmax", "uknots",
                            "uorder", "vknots", "vorder"},
                       d);
  }
  Slot type, subdivisions, interpolateboundary;

 protected:
  void extra_slots(SlotTable& t) override {
    t.add(&type);
    t.add(&subdivisions);
    t.add(&interpolateboundary);
  }
  uint64_t topology_params() const override { return value_sig({&type, &subdivisions, &interpolateboundary}); }
  void evaluate_topology(RefreshContext& ctx) override {
    nodes::SubdivisionOptions o;
    int flag = type.as_int();
    if (!nodes::scheme_from_flag(flag, o.scheme)) {
      o.scheme = nodes::Scheme::CatmullClark;
      if (ctx.diags().once(what() + ":scheme:" + std::to_string(flag)))
        ctx.diags().warning(type.source.loc, what() + ": subdivision type " + std::to_string(flag) +
                                                 " is not implemented by slideview; using Catmull-Clark");
    }
    o.levels = std::max(0, subdivisions.as_int());
    // One cap for memory and for the subdivider's own level limit, so that one warning
    // says why (the subdivider would otherwise cap again and warn with another number).
    const size_t facets = control().facet_count();
    const nodes::LevelCap cap = nodes::cap_subdivision_levels(facets, o.levels);
    if (cap.levels < o.levels) {
      if (ctx.diags().once(what() + ":levels:" + std::to_string(o.levels)))
        ctx.diags().warning(subdivisions.source.loc,
                            what() + ": " + std::to_string(o.levels) + " subdivisions " +
                                (cap.by_facets ? "of " + std::to_string(facets) + " facets would exceed " +
                                                     std::to_string(nodes::kMaxSubdivisionFacets / 1'000'000) +
                                                     "M facets"
                                               : "are more than the " + std::to_string(cap.levels) +
                                                     " slideview makes") +
                                "; using " + std::to_string(cap.levels));
      o.levels = cap.levels;
    }
    int ib = interpolateboundary.as_int();
    o.boundary = ib == 0 ? nodes::BoundaryInterpolation::None
                 : ib == 2 ? nodes::BoundaryInterpolation::EdgeAndCorner
                           : nodes::BoundaryInterpolation::EdgeOnly;
    sub_.rebuild(control(), o);
    for (const std::string& w : sub_.warnings())
      if (ctx.diags().once(what() + ":" + w)) ctx.diags().warning(loc(), what() + ": " + w);
  }
  bool evaluate_geometry(RefreshContext&) override {
    sub_.update_positions(control().position);
    return false;
  }
  const qe::Mesh* result_mesh() const override { return &sub_.result(); }

 private:
  nodes::Subdivider sub_;
};

// ---- offset ---------------------------------------------------------------------------
class OffsetNode : public ContainerNode {
 public:
  OffsetNode(const slf::Statement& st, Diagnostics& d) : ContainerNode(NodeKind::Offset, st, d) {
    type = read_scalar(st, "type", 0.0);  // SLF_OFFSET_ANGULAR (spec 11.1)
    height = read_scalar(st, "height", 0.0);
    width = read_scalar(st, "width", 0.0);
  }
  Slot type, height, width;

 protected:
  void extra_slots(SlotTable& t) override {
    t.add(&type);
    t.add(&height);
    t.add(&width);
  }
  bool needs_closed() const override { return false; }
  uint64_t topology_params() const override { return value_sig({&type}); }
  uint64_t geometry_params() const override { return value_sig({&height, &width}); }
  void evaluate_topology(RefreshContext& ctx) override {
    nodes::OffsetType t;
    if (!nodes::offset_type_from_slf(type.as_int(), t)) {
      t = nodes::OffsetType::Angular;
      if (ctx.diags().once(what() + ":type:" + std::to_string(type.as_int())))
        ctx.diags().warning(type.source.loc, what() + ": offset type " + std::to_string(type.as_int()) +
                                                 " is not one of SLF_OFFSET_ANGULAR/ROUNDED/PERFORATED; using ANGULAR");
    }
    off_.rebuild(control(), t, finite(height.number), finite(width.number));
    report(ctx);
  }
  bool evaluate_geometry(RefreshContext& ctx) override {
    uint64_t before = off_.stats().topology_builds;
    off_.update(control(), finite(height.number), finite(width.number));
    report(ctx);
    return off_.stats().topology_builds != before;
  }
  const qe::Mesh* result_mesh() const override { return &off_.result(); }

 private:
  static double finite(double v) { return std::isfinite(v) ? v : 0.0; }
  void report(RefreshContext& ctx) {
    size_t si = off_.stats().self_intersections;
    set_extra(stats_, "self_intersections", si == static_cast<size_t>(-1) ? -1.0 : static_cast<double>(si));
    if (si != static_cast<size_t>(-1) && si > 0 && ctx.diags().once(what() + ":selfx"))
      ctx.diags().warning(loc(), what() + ": the offset surface intersects itself (" + std::to_string(si) +
                                     " facet pairs); offsets are naive (seed)");
  }
  nodes::Offsetter off_;
};

// ---- dual -----------------------------------------------------------------------------
class DualNode : public ContainerNode {
 public:
  DualNode(const slf::Statement& st, Diagnostics& d) : ContainerNode(NodeKind::Dual, st, d) {}

 protected:
  uint64_t topology_params() const override { return 1; }
  void evaluate_topology(RefreshContext&) override { nodes::dual_mesh(control(), dual_); }
  bool evaluate_geometry(RefreshContext&) override {
    // Dual vertices sit at facet centroids: recompute them (same topology).
    qe::Mesh fresh;
    nodes::dual_mesh(control(), fresh);
    if (fresh.vertex_count() != dual_.vertex_count()) {
      dual_ = std::move(fresh);
      return true;
    }
    dual_.position = fresh.position;
    return false;
  }
  const qe::Mesh* result_mesh() const override { return &dual_; }

 private:
  qe::Mesh dual_;
};

// ---- mirror ---------------------------------------------------------------------------
class MirrorNode : public ContainerNode {
 public:
  MirrorNode(const slf::Statement& st, Diagnostics& d) : ContainerNode(NodeKind::Mirror, st, d) {}

 protected:
  bool needs_closed() const override { return false; }
  uint64_t topology_params() const override { return 1; }
  void evaluate_topology(RefreshContext&) override { nodes::mirror_mesh(control(), mirrored_); }
  bool evaluate_geometry(RefreshContext&) override {
    mirrored_.position = control().position;  // mirroring keeps every vertex where it is
    return false;
  }
  const qe::Mesh* result_mesh() const override { return &mirrored_; }

 private:
  qe::Mesh mirrored_;
};

}  // namespace

std::unique_ptr<Node> make_subdivision_node(const slf::Statement& st, Diagnostics& d) {
  return std::make_unique<SubdivisionNode>(st, d);
}
std::unique_ptr<Node> make_offset_node(const slf::Statement& st, Diagnostics& d) {
  return std::make_unique<OffsetNode>(st, d);
}
std::unique_ptr<Node> make_dual_node(const slf::Statement& st, Diagnostics& d) {
  return std::make_unique<DualNode>(st, d);
}
std::unique_ptr<Node> make_mirror_node(const slf::Statement& st, Diagnostics& d) {
  return std::make_unique<MirrorNode>(st, d);
}

}  // namespace slv::scene
