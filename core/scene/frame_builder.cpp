// Scene::build_frame: flattens the DAG into per-window views of draw items, applying
// instance transforms and attribute inheritance (spec 11.5: the innermost explicit
// surface/shading wins, SLF_INHERIT defers upward; lod is the minimum along the path),
// and synthesises the default view of spec 11.4 when the file has no render statement.
#include <algorithm>
#include <cmath>
#include <set>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "scene/instances.h"
#include "scene/nodes/camera.h"
#include "scene/nodes/light.h"
#include "scene/nodes/render.h"
#include "scene/nodes/surface.h"
#include "scene/nodes/viewport.h"
#include "scene/nodes/window.h"
#include "scene/scene.h"

namespace slv::scene {

namespace {

struct Attr {
  int surface = -1;                   // surface index; -1 = default
  Shading shading = Shading::Inherit;
  Lod lod = Lod::Full;
};

Attr inherit(Attr a, const Slot& surface, const Slot& shading, const Slot& lod, const Scene& s) {
  if (!surface.text.empty()) {
    int idx = s.surface_index(surface.text);
    if (idx >= 0) a.surface = idx;
  }
  int sh = shading.as_int();
  if (sh >= 1 && sh <= 4) a.shading = static_cast<Shading>(sh);
  int l = std::clamp(lod.as_int(), 0, 3);
  a.lod = static_cast<Lod>(std::min(static_cast<int>(a.lod), l));
  return a;
}

glm::vec3 vec3_of(std::span<const Slot> v, size_t i = 0) {
  return {static_cast<float>(v[i].number), static_cast<float>(v[i + 1].number),
          static_cast<float>(v[i + 2].number)};
}

class Flattener {
 public:
  Flattener(const Scene& s, Frame& f, Diagnostics& d) : scene_(s), frame_(f), diags_(d) {}

  void emit(Node* node, const glm::dmat4& m, Attr attr, View& view, int depth) {
    if (!node || !node->is_geometry() || depth > kMaxInstanceDepth) return;  // reported by refresh
    auto& g = static_cast<GeometryNode&>(*node);
    attr = inherit(attr, g.common.surface, g.common.shading, g.common.lod, scene_);
    if (attr.lod == Lod::Off) return;
    if (g.draws_instances()) {
      // A group met again on the way down instances itself (reported when the scene
      // was refreshed): cut there. Only depth would stop it otherwise, after drawing
      // the chain 64 levels deep, and exponentially often if it instances itself twice.
      if (std::find(path_.begin(), path_.end(), &g) != path_.end()) return;
      path_.push_back(&g);
      for (const Instance& in : g.instance_list()->items) {
        Attr a = inherit(attr, in.surface(), in.shading(), in.lod(), scene_);
        emit(in.target, m * in.matrix(), a, view, depth + 1);
      }
      path_.pop_back();
      return;
    }
    const GeometryOutput& out = g.output();
    for (const ExtraSurface& es : out.surfaces) {
      if (es.buffers.positions.empty()) continue;
      DrawItem item;
      item.mesh = &es.buffers;
      item.model = glm::mat4(m);
      item.unlit = true;
      item.solid = false;
      item.shading = Shading::Flat;
      item.lod = attr.lod;
      item.node_id = g.id();
      view.items.push_back(item);
      grow_bbox(es.buffers, m);
    }
    const Material material = attr.surface >= 0 && static_cast<size_t>(attr.surface) < frame_.materials.size()
                                  ? frame_.materials[static_cast<size_t>(attr.surface)]
                                  : Material{};
    if (out.draw_surface && !out.buffers.positions.empty()) {
      DrawItem item;
      item.mesh = &out.buffers;
      item.model = glm::mat4(m);
      item.material = material;
      item.shading = attr.shading == Shading::Inherit ? Shading::Flat : attr.shading;
      item.lod = attr.lod;
      item.solid = g.common.solid.as_int() == 0;  // SLF_SOLID
      item.node_id = g.id();
      view.items.push_back(item);
      grow_bbox(out.buffers, m);
      // A map needs coordinates: hulls, terrains, generalfaces and the containers'
      // results make none (docs/nodes-textures.md).
      if (material.texture_mode == TextureMode::Map && out.buffers.texcoords.empty() &&
          diags_.once("texture-without-coordinates:" + g.id()))
        diags_.warning(g.loc(), g.keyword() + " " + g.id() +
                                    " has no texture coordinates; its texture map is not drawn (the surface's colour is)");
    }
    if (!out.lines.points.empty()) {  // a curve: lines in the inherited surface colour
      DrawItem item;
      item.lines = &out.lines;
      item.model = glm::mat4(m);
      item.material = material;
      item.unlit = true;
      item.solid = false;
      item.lod = attr.lod;
      item.node_id = g.id();
      view.items.push_back(item);
      for (const glm::vec3& p : out.lines.points) grow_point(m, glm::dvec3(p));
    }
    for (const Overlay& o : out.overlays) {
      for (const glm::vec3& p : o.lines.points) grow_point(m, glm::dvec3(p));
      for (const glm::vec3& p : o.points.points) grow_point(m, glm::dvec3(p));
      Overlay copy = o;
      copy.model = glm::mat4(m) * o.model;
      view.overlays.push_back(std::move(copy));
    }
  }

  void grow_bbox(const MeshBuffers& b, const glm::dmat4& m) {
    for (int i = 0; i < 8; ++i) {
      glm::dvec3 c((i & 1) ? b.bbox_max.x : b.bbox_min.x, (i & 2) ? b.bbox_max.y : b.bbox_min.y,
                   (i & 4) ? b.bbox_max.z : b.bbox_min.z);
      glm::dvec3 w = glm::dvec3(m * glm::dvec4(c, 1.0));
      lo_ = glm::min(lo_, w);
      hi_ = glm::max(hi_, w);
      any_ = true;
    }
  }
  void grow_point(const glm::dmat4& m, const glm::dvec3& p) {
    glm::dvec3 w = glm::dvec3(m * glm::dvec4(p, 1.0));
    lo_ = glm::min(lo_, w);
    hi_ = glm::max(hi_, w);
    any_ = true;
  }
  bool any() const { return any_; }
  glm::dvec3 lo() const { return lo_; }
  glm::dvec3 hi() const { return hi_; }
  void reset_bbox() { lo_ = glm::dvec3(1e300); hi_ = glm::dvec3(-1e300); any_ = false; }

 private:
  const Scene& scene_;
  Frame& frame_;
  Diagnostics& diags_;
  std::vector<const GeometryNode*> path_;  // the groups being drawn into, outermost first
  glm::dvec3 lo_{1e300}, hi_{-1e300};
  bool any_ = false;
};

Light light_from(const LightNode& ln, const glm::dmat4& m) {
  const FieldValues& f = ln.fields();
  Light l;
  l.type = ln.type();
  l.color = vec3_of(f.slots("color"));
  l.position = glm::vec3(m * glm::dvec4(0, 0, 0, 1));
  glm::dvec3 d = glm::dvec3(m * glm::dvec4(0, 0, -1, 0));
  l.direction = glm::length(d) > 0 ? glm::vec3(glm::normalize(d)) : glm::vec3(0, 0, -1);
  l.deaddistance = static_cast<float>(f.scalar("deaddistance").number);
  l.falloff = static_cast<float>(f.scalar("falloff").number);
  l.angularfalloff = static_cast<float>(f.scalar("angularfalloff").number);
  l.angle_deg = static_cast<float>(f.scalar("angle").number);
  return l;
}

// Places a perspective camera so the bounding box fills the view (spec 11.4): the
// distance is the smallest at which all eight corners are inside the frustum of a
// viewport of the given aspect.
void frame_camera(View& v, glm::dvec3 lo, glm::dvec3 hi, double aspect) {
  glm::dvec3 c = 0.5 * (lo + hi);
  double r = 0.5 * glm::length(hi - lo);
  if (!(r > 1e-12) || !std::isfinite(r)) {
    lo = c - glm::dvec3(1.0);
    hi = c + glm::dvec3(1.0);
    r = std::sqrt(3.0);
  }
  // A moderate field of view (about 31 degrees vertically): wide angles distort the
  // picture of a small scene seen from close by.
  const double half = 0.28;
  v.perspective = true;
  v.left = v.bottom = static_cast<float>(-half);
  v.right = v.top = static_cast<float>(half);
  double tan_v = half, tan_h = half * std::max(aspect, 1e-3);  // keep_ratio widens x
  glm::dvec3 dir = glm::normalize(glm::dvec3(0.5, 0.45, 1.0));  // a three-quarter view from above
  glm::dvec3 z = dir, x = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), z)), y = glm::cross(z, x);
  double dist = 0.0;
  for (int i = 0; i < 8; ++i) {
    glm::dvec3 p((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    glm::dvec3 q = p - c;
    double cx = glm::dot(q, x), cy = glm::dot(q, y), cz = glm::dot(q, z);
    dist = std::max({dist, cz + std::abs(cx) / tan_h, cz + std::abs(cy) / tan_v});
  }
  dist = std::max(dist * 1.08, r * 1.5);  // a margin, and always well outside the scene
  glm::dvec3 eye = c + dir * dist;
  glm::dmat4 cam(1.0);
  cam[0] = glm::dvec4(x, 0);
  cam[1] = glm::dvec4(y, 0);
  cam[2] = glm::dvec4(z, 0);
  cam[3] = glm::dvec4(eye, 1);
  v.view = glm::mat4(glm::inverse(cam));
  v.eye = glm::vec3(eye);
  v.znear = static_cast<float>(std::max(dist - r * 1.5, dist * 0.01));
  v.zfar = static_cast<float>(dist + r * 1.5);
}

}  // namespace

void Scene::build_frame(Frame& frame, const FrameOptions& options) {
  frame.windows.clear();
  frame.materials.clear();
  for (const SurfaceNode* s : surfaces_by_index_)
    frame.materials.push_back(s ? s->material() : Material{});
  Flattener flat(*this, frame, diags_);

  std::vector<const RenderNode*> active;
  for (const RenderNode* r : renders_)
    if (r->resolved_ok) active.push_back(r);

  if (active.empty()) {
    // Spec 11.4: no render statement -> a default window, camera and head light;
    // roots are the top-level geometry nodes that nothing instances.
    WindowFrame w;
    w.id = "slideview";
    w.background = glm::vec3(0.12f);
    w.width_hint = options.default_width;
    w.height_hint = options.default_height;
    View v;
    std::set<const Node*> instanced;
    for (const auto& [id, n] : nodes_.byid)
      if (n->is_geometry())
        if (const InstanceList* l = static_cast<GeometryNode*>(n.get())->instance_list())
          for (const Instance& in : l->items) instanced.insert(in.target);
    for (Node* n : order_)
      if (n->is_geometry() && !instanced.count(n) && n->kind() != NodeKind::Camera &&
          n->kind() != NodeKind::Light) {
        flat.emit(n, glm::dmat4(1.0), Attr{}, v, 0);
        v.roots.emplace_back(n, glm::dmat4(1.0));
      }
    frame_camera(v, flat.any() ? flat.lo() : glm::dvec3(-1), flat.any() ? flat.hi() : glm::dvec3(1),
                 double(options.default_width) / std::max(1, options.default_height));
    Light amb;
    amb.type = LightType::Ambient;
    amb.color = glm::vec3(0.2f);
    Light head;
    head.type = LightType::Directional;
    head.color = glm::vec3(0.8f);
    head.direction = -glm::normalize(glm::vec3(glm::inverse(v.view)[2]));
    v.lights = {amb, head};
    w.views.push_back(std::move(v));
    frame.windows.push_back(std::move(w));
    return;
  }

  for (const RenderNode* r : active) {
    const WindowNode* wn = r->viewport->window;
    if (!wn) continue;
    auto wit = std::find_if(frame.windows.begin(), frame.windows.end(),
                            [&](const WindowFrame& w) { return w.id == wn->id(); });
    if (wit == frame.windows.end()) {
      WindowFrame w;
      w.id = wn->id();
      const FieldValues& wf = wn->fields();
      std::span<const Slot> size = wf.slots("size"), origin = wf.slots("origin");
      w.background = vec3_of(wf.slots("background"));
      // Window sizes are fractions of the screen; headless runs use a nominal
      // 1600x1200 screen, so the default size (0.5 0.5) is 800x600.
      w.width_hint = std::clamp(static_cast<int>(std::lround(size[0].number * options.screen_width)), 16, 8192);
      w.height_hint = std::clamp(static_cast<int>(std::lround(size[1].number * options.screen_height)), 16, 8192);
      w.origin_x = static_cast<float>(origin[0].number);
      w.origin_y = static_cast<float>(origin[1].number);
      w.resize = wf.scalar("resize").as_bool();
      w.ratio = wf.scalar("ratio").as_bool();
      frame.windows.push_back(std::move(w));
      wit = frame.windows.end() - 1;
    }
    View v;
    std::span<const Slot> vo = r->viewport->fields().slots("origin"), vs = r->viewport->fields().slots("size");
    v.x = static_cast<float>(vo[0].number);
    v.y = static_cast<float>(vo[1].number);
    v.w = static_cast<float>(vs[0].number);
    v.h = static_cast<float>(vs[1].number);
    v.keep_ratio = wn->fields().scalar("ratio").as_bool();
    v.tcltag = r->tcltag;
    glm::dmat4 cam_world(1.0);
    Node* cam = resolve_path(r->camera, &cam_world);
    if (cam && cam->kind() == NodeKind::Camera) {
      const auto& c = static_cast<const CameraNode&>(*cam);
      v.perspective = c.projection() != slf::Projection::Parallel;
      std::span<const Slot> frustum = c.frustum();
      v.left = static_cast<float>(frustum[0].number);
      v.bottom = static_cast<float>(frustum[1].number);
      v.zfar = static_cast<float>(-frustum[2].number);
      v.right = static_cast<float>(frustum[3].number);
      v.top = static_cast<float>(frustum[4].number);
      v.znear = static_cast<float>(-frustum[5].number);
      v.view = glm::mat4(glm::inverse(cam_world));
      v.eye = glm::vec3(cam_world[3]);
    } else if (diags_.once("render-camera:" + r->camera.text)) {
      diags_.error(r->camera.loc, "render " + r->viewport_id + ": '" + r->camera.text +
                                      "' is not a camera");
    }
    for (const Path& lp : r->lights) {
      glm::dmat4 lw(1.0);
      Node* ln = resolve_path(lp, &lw);
      if (ln && ln->kind() == NodeKind::Light)
        v.lights.push_back(light_from(static_cast<const LightNode&>(*ln), lw));
      else if (diags_.once("render-light:" + lp.text))
        diags_.error(lp.loc, "render " + r->viewport_id + ": '" + lp.text + "' is not a light");
    }
    glm::dmat4 root_world(1.0);
    Node* root = resolve_path(r->root, &root_world);
    flat.emit(root, root_world, Attr{}, v, 0);
    if (root) v.roots.emplace_back(root, root_world);
    wit->views.push_back(std::move(v));
  }
}

}  // namespace slv::scene
