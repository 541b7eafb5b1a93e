// The scene's nodes. Every statement kind becomes one Node subclass; nodes that can be
// instanced and drawn are GeometryNodes and publish a GeometryOutput in their own
// frame, which the frame builder draws and container nodes (subdivision, offset, dual,
// mirror) merge.
//
// Every node is made from a statement and the statement's declaration (slf/schema.h):
// its fields become slots in `fields_` (FieldValues), which reach the slot table
// without the node listing them.
//
// Dirty tracking: each frame every geometry node is refreshed once (children first,
// through RefreshContext::refresh), by one skeleton, GeometryNode::refresh: it gathers
// the node's input signatures by role (the declared fields' slot versions, plus what
// the node adds in add_inputs: point lists, instanced pieces), compares them with those
// of the last evaluation, and calls evaluate_topology, evaluate_geometry or
// evaluate_view accordingly; it times the evaluation, counts topology builds and
// geometry updates, publishes the result and (in debug builds) checks the result's
// kernel invariants. A node writes only its evaluations.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/builder.h"
#include "quadedge/mesh.h"
#include "geom/texture_domain.h"
#include "scene/draw_list.h"
#include "scene/field_values.h"
#include "scene/slot.h"
#include "slf/ast.h"
#include "util/diagnostics.h"
#include "util/progress.h"

namespace slv::scene {

class Scene;
class InstanceList;

enum class NodeKind {
  Surface, Point, Face, Object, Group, Camera, Light, Window, Viewport, Render,
  Mesh, ConvexHull, Terrain, GeneralFace, Subdivision, Offset, Dual, Mirror,
  Primitive,    // sphere, cylinder, cone, disk, ring, torus (nodes/primitives.h)
  ControlPoint, Polyline, BSplineCurve, BezierCurve,
  CrossSection, Sweep,
  Unsupported,  // parsed statements whose node kind is not implemented yet
};

class Node {
 public:
  // Reads the statement's fields by its declaration (slf::find_statement).
  Node(NodeKind kind, const slf::Statement& st, Diagnostics& d);
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  NodeKind kind() const { return kind_; }
  const std::string& keyword() const { return keyword_; }
  const std::string& id() const { return id_; }
  SourceLoc loc() const { return loc_; }

  // Hands every scripted slot to the table (called after creation): the declared
  // fields' slots; nodes with slots of their own (coordinates, instances) add those.
  virtual void collect_slots(SlotTable& t) { fields_.collect(t); }
  // Resolves names to nodes (after every tclinit block ran). Unresolved names are
  // diagnostics naming this statement.
  virtual void resolve(Scene&, Diagnostics&) {}
  virtual bool is_geometry() const { return false; }

 protected:
  FieldValues fields_;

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
  // Curves (polyline, bsplinecurve, beziercurve): segments (2 points each) drawn unlit
  // in the colour of the item's inherited surface, lines.width_px wide (lines.color is
  // not used). Curves have no facets: a container instancing one gets nothing from it.
  LineSet lines;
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

// The attributes every geometry node takes (solid, surface, shading, lod), which the
// frame builder reads: references into the node's fields.
struct CommonFields {
  const Slot& solid;
  const Slot& surface;
  const Slot& shading;
  const Slot& lod;
};

// The signatures of a node's inputs by role, as the refresh skeleton compares them.
struct InputSignatures {
  uint64_t topology = 0, geometry = 0, view = 0;
};

class GeometryNode : public Node {
 public:
  GeometryNode(NodeKind kind, const slf::Statement& st, Diagnostics& d);
  ~GeometryNode() override;
  bool is_geometry() const override { return true; }

  const CommonFields common;
  const GeometryOutput& output() const { return out_; }
  const NodeStats& stats() const { return stats_; }
  uint64_t refreshed_frame = 0;
  bool refreshing = false;

  // Brings output() up to date; called once per frame through RefreshContext. The one
  // refresh skeleton: see the top of this file.
  void refresh(RefreshContext& ctx);
  // Mesh-family nodes publish their quad-edge mesh (export, stats); others nullptr.
  virtual const qe::Mesh* mesh() const { return nullptr; }
  // Group-like nodes (group, subdivision, offset, dual, mirror) have instances.
  virtual const InstanceList* instance_list() const { return nullptr; }
  // Containers draw their own output, not their instances; groups draw through.
  virtual bool draws_instances() const { return false; }
  // The common `texture` field as the corners of texture space that a parametric
  // node's (u, v) square maps to (geom/texture_domain.h): 2 coordinates give a
  // rectangle, 3 a parallelogram (D = A + C - B), 4 a bilinear patch; 1 is warned
  // about once and reads as the unit square, as does the field's absence.
  geom::TextureDomain texture_domain(Diagnostics& d) const;
  // The last evaluation was cancelled (Esc during a long one): mesh() may be half made
  // and must not be read until an input changes and the node is rebuilt.
  bool cancelled() const { return rebuild_next_; }

 protected:
  // Inputs besides the declared fields, mixed into `in` by role: the points a node
  // takes, the pieces a container merges (refreshing them first). Runs every frame.
  virtual void add_inputs(RefreshContext&, InputSignatures&) {}
  // A topology input changed (or this is the first evaluation): rebuild the result.
  virtual void evaluate_topology(RefreshContext& ctx) = 0;
  // Only geometry inputs changed: move the result's positions. Returns true when the
  // result's topology changed anyway (moved points flip a triangulation's edges); by
  // default a node re-evaluates its topology.
  virtual bool evaluate_geometry(RefreshContext& ctx) {
    evaluate_topology(ctx);
    return true;
  }
  // Anything changed: redo what the node draws beside its result (overlays, extra
  // surfaces, whether the surface is drawn).
  virtual void evaluate_view(RefreshContext&) {}
  // Makes out_ (buffers, facets for containers, versions) and the counts of stats_
  // from the result; by default from mesh() through a MeshPublisher.
  virtual void publish(bool topology_changed);

  GeometryOutput out_;
  NodeStats stats_;

 private:
  std::unique_ptr<class MeshPublisher> publisher_;
  std::string cancelled_message(const progress::Report& r) const;

  InputSignatures last_;
  bool evaluated_ = false;
  bool rebuild_next_ = false;  // a cancelled evaluation left the working state half made
};

}  // namespace slv::scene
