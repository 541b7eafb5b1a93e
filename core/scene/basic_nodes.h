// The non-mesh statements: surface, point, face, camera, light, window, viewport,
// render. Each is plain data in slots; the frame builder reads them.
#pragma once

#include <string>
#include <vector>

#include "scene/node.h"
#include "slf/ast.h"

namespace slv::scene {

class SurfaceNode : public Node {
 public:
  SurfaceNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  Material material() const;
  std::vector<Slot> color, reflectivity;
  Slot exponent, metallic;
  std::string bitmap, ribbegin, ribend;
};

class PointNode : public Node {
 public:
  PointNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  glm::dvec3 position() const { return {xyz[0].number, xyz[1].number, xyz[2].number}; }
  uint64_t version() const { return mix(mix(xyz[0].version, xyz[1].version), xyz[2].version); }
  std::vector<Slot> xyz, texture;
};

class FaceNode : public Node {
 public:
  FaceNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  std::vector<std::string> point_ids;
  std::vector<const PointNode*> points;  // resolved; nullptr where unresolved
  std::string surface_id;
  const SurfaceNode* surface = nullptr;
};

class CameraNode : public Node {
 public:
  CameraNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  Slot projection;
  std::vector<Slot> frustum;  // xmin ymin zmin xmax ymax zmax
};

class LightNode : public Node {
 public:
  LightNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  Slot type, deaddistance, falloff, angularfalloff, angle;
  std::vector<Slot> color;
};

class WindowNode : public Node {
 public:
  WindowNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  std::vector<Slot> background, origin, size;
  Slot resize, ratio;
};

class ViewportNode : public Node {
 public:
  ViewportNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  void resolve(Scene& s, Diagnostics& d) override;
  std::string window_id;
  const WindowNode* window = nullptr;
  std::vector<Slot> origin, size;
};

// A path a.b.c: a top-level node, then instance ids down the hierarchy.
struct Path {
  std::vector<std::string> parts;
  std::string text;
  SourceLoc loc;
};
Path parse_path(const std::string& text, SourceLoc loc);

class RenderNode : public Node {
 public:
  RenderNode(const slf::Statement& st, Diagnostics& d);
  void resolve(Scene& s, Diagnostics& d) override;
  std::string viewport_id;
  const ViewportNode* viewport = nullptr;
  Path camera, root;
  std::vector<Path> lights;
  std::string tcltag;
  bool resolved_ok = false;
};

}  // namespace slv::scene
