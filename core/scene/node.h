// The scene's nodes. Every statement kind becomes one Node subclass; nodes that can be
// instanced and drawn are GeometryNodes and publish a GeometryOutput in their own
// frame, which the frame builder draws and container nodes (subdivision, offset, dual,
// mirror) merge.
//
// Dirty tracking: each frame every node is refreshed once (children first, through
// RefreshContext::refresh). A node compares the versions of its inputs (its slots'
// versions, its children's output versions) with those of its last evaluation and
// does no work when nothing changed; otherwise it rebuilds topology or only
// positions, and bumps its output's topology_version / geometry_version.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/builder.h"
#include "quadedge/mesh.h"
#include "scene/draw_list.h"
#include "scene/slot.h"
#include "util/diagnostics.h"

namespace slv::scene {

class Scene;
class InstanceList;

enum class NodeKind {
  Surface, Point, Face, Object, Group, Camera, Light, Window, Viewport, Render,
  Mesh, ConvexHull, Terrain, GeneralFace, Subdivision, Offset, Dual, Mirror,
  Unsupported,  // parsed statements whose node kind is not implemented yet
};

// Combines versions into one signature (order-sensitive).
inline uint64_t mix(uint64_t h, uint64_t v) {
  return (h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2))) * 0xff51afd7ed558ccdull;
}

class Node {
 public:
  Node(NodeKind kind, std::string keyword, std::string id, SourceLoc loc)
      : kind_(kind), keyword_(std::move(keyword)), id_(std::move(id)), loc_(loc) {}
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  NodeKind kind() const { return kind_; }
  const std::string& keyword() const { return keyword_; }
  const std::string& id() const { return id_; }
  SourceLoc loc() const { return loc_; }

  // Hands every scripted slot to the table (called after creation).
  virtual void collect_slots(SlotTable&) {}
  // Resolves names to nodes (after every tclinit block ran). Unresolved names are
  // diagnostics naming this statement.
  virtual void resolve(Scene&, Diagnostics&) {}
  virtual bool is_geometry() const { return false; }

 private:
  NodeKind kind_;
  std::string keyword_, id_;
  SourceLoc loc_;
};

// Facets in a node's own frame, as containers merge them: the kernel's polygon soup
// (positions, facet loops, per-facet surface, sharp edges, corner flags).
using FacetSet = qe::PolygonSoup;

struct NodeStats {
  size_t vertices = 0, edges = 0, facets = 0, boundary_edges = 0;
  long genus = -1;  // -1 where not defined
  uint64_t topology_builds = 0, geometry_updates = 0;
  double eval_ms = 0.0;  // last evaluation
  glm::dvec3 bbox_min{0.0}, bbox_max{0.0};
  // Node-specific counters (e.g. delaunay_flip_repairs, offset_retraces), by name.
  std::vector<std::pair<std::string, double>> extra;
};

// A coloured, unlit surface a node draws beside its mesh (Voronoi cones and planes).
struct ExtraSurface {
  OverlayKind kind = OverlayKind::Voronoi;
  MeshBuffers buffers;
};

struct GeometryOutput {
  FacetSet facets;              // for containers
  MeshBuffers buffers;          // for drawing
  bool draw_surface = true;     // false: the mesh exists (for containers) but is not drawn
  std::vector<ExtraSurface> surfaces;
  std::vector<Overlay> overlays;  // control mesh, boundary, Voronoi, ... (node frame)
  uint64_t topology_version = 0;  // bumps when facets' connectivity changed
  uint64_t geometry_version = 0;  // bumps when positions changed
};

// How deep instances may nest (a group in a group ...): deeper chains are cut, with
// one error, by every walk over them (refresh, merge, draw list, overlay tree), which
// all recurse: a file nesting 20000 groups overflowed the stack.
inline constexpr int kMaxInstanceDepth = 64;

class RefreshContext {
 public:
  RefreshContext(Scene& scene, Diagnostics& diags, uint64_t frame)
      : scene_(scene), diags_(diags), frame_(frame) {}
  Scene& scene() { return scene_; }
  Diagnostics& diags() { return diags_; }
  uint64_t frame() const { return frame_; }
  // Refreshes `node` if it was not refreshed this frame. Returns false when `node` is
  // nested too deep (kMaxInstanceDepth) or being refreshed already (it instances
  // itself, through any chain): the cycle is
  // reported once and cut there, and the caller must leave `node` out, since its
  // output is still the previous frame's (taking it in would feed a container its own
  // result, growing it every frame).
  bool refresh(class GeometryNode& node);
  // The same cycle met by a walk that does not refresh (a group instancing itself).
  void report_cycle(const Node& node);
  // A chain of instances deeper than kMaxInstanceDepth, cut at `node`.
  void report_too_deep(const Node& node);

 private:
  Scene& scene_;
  Diagnostics& diags_;
  uint64_t frame_;
  int depth_ = 0;  // refresh() calls in progress
};

// Common geometry fields: solid, surface, shading, lod, ribbegin, ribend, texture.
struct CommonFields {
  Slot solid, surface, shading, lod;
  std::string ribbegin, ribend;
  std::vector<Slot> texture;  // kept; used by parametric primitives later
};

class GeometryNode : public Node {
 public:
  using Node::Node;
  bool is_geometry() const override { return true; }

  CommonFields common;
  const GeometryOutput& output() const { return out_; }
  const NodeStats& stats() const { return stats_; }
  // Warnings and errors this node raised in its last evaluation, for the overlay.
  uint64_t refreshed_frame = 0;
  bool refreshing = false;

  // Brings output() up to date; called once per frame through RefreshContext.
  virtual void refresh(RefreshContext& ctx) = 0;
  // Mesh-family nodes publish their quad-edge mesh (export, stats); others nullptr.
  virtual const qe::Mesh* mesh() const { return nullptr; }
  // Group-like nodes (group, subdivision, offset, dual, mirror) have instances.
  virtual const InstanceList* instance_list() const { return nullptr; }
  // Containers draw their own output, not their instances; groups draw through.
  virtual bool draws_instances() const { return false; }
  void collect_slots(SlotTable& t) override;

 protected:
  GeometryOutput out_;
  NodeStats stats_;
};

}  // namespace slv::scene
