#include "scene/basic_nodes.h"

#include "scene/fields.h"
#include "scene/scene.h"

namespace slv::scene {

namespace {
void add_all(SlotTable& t, std::vector<Slot>& v) {
  for (Slot& s : v) t.add(&s);
}
std::string positional_word(const slf::Statement& st, size_t i) {
  if (i < st.positional.size() && !st.positional[i].elems.empty())
    return st.positional[i].elems.front().text;
  return {};
}
SourceLoc positional_loc(const slf::Statement& st, size_t i) {
  return i < st.positional.size() ? st.positional[i].loc : st.loc;
}
}  // namespace

// ---- surface ------------------------------------------------------------------------
SurfaceNode::SurfaceNode(const slf::Statement& st, Diagnostics&)
    : Node(NodeKind::Surface, st.keyword, st.id, st.loc) {
  color = read_vec(st, "color", 3, {0.5, 0.5, 0.5});
  reflectivity = read_vec(st, "reflectivity", 3, {1.0, 1.0, 1.0});
  exponent = read_scalar(st, "exponent", 1.0);
  metallic = read_scalar(st, "metallic", 0.0);
  bitmap = read_word(st, "bitmap");
  ribbegin = read_word(st, "ribbegin");
  ribend = read_word(st, "ribend");
}
void SurfaceNode::collect_slots(SlotTable& t) {
  add_all(t, color);
  add_all(t, reflectivity);
  t.add(&exponent);
  t.add(&metallic);
}
Material SurfaceNode::material() const {
  Material m;
  m.color = glm::vec3(color[0].number, color[1].number, color[2].number);
  m.ka = static_cast<float>(reflectivity[0].number);
  m.kd = static_cast<float>(reflectivity[1].number);
  m.ks = static_cast<float>(reflectivity[2].number);
  m.exponent = static_cast<float>(exponent.number);
  m.metallic = static_cast<float>(metallic.number);
  return m;
}

// ---- point --------------------------------------------------------------------------
PointNode::PointNode(const slf::Statement& st, Diagnostics& d)
    : Node(NodeKind::Point, st.keyword, st.id, st.loc) {
  if (!st.positional.empty()) {
    xyz = make_coordinate_slots(st.positional[0].elems, "point " + st.id, d);
  }
  if (xyz.size() != 3 && !st.positional.empty())
    d.error_once(st.loc, "point " + st.id + ": expected 3 coordinates, found " +
                        std::to_string(xyz.size()));
  while (xyz.size() < 3) xyz.push_back(make_number_slot(0.0));
  xyz.resize(3);
  if (st.field("texture")) texture = read_vec(st, "texture", 3, {0, 0, 0});
}
void PointNode::collect_slots(SlotTable& t) {
  add_all(t, xyz);
  add_all(t, texture);
}

// ---- face ---------------------------------------------------------------------------
FaceNode::FaceNode(const slf::Statement& st, Diagnostics&)
    : Node(NodeKind::Face, st.keyword, st.id, st.loc) {
  if (!st.positional.empty()) point_ids = list_words(st.positional[0]);
  surface_id = read_word(st, "surface");
}
void FaceNode::resolve(Scene& s, Diagnostics& d) {
  points.clear();
  for (const std::string& p : point_ids) {
    const PointNode* pn = s.find_point(p);
    if (!pn) d.error_once(loc(), "face " + id() + ": unknown point '" + p + "'");
    points.push_back(pn);
  }
  if (points.size() < 3)
    d.warning(loc(), "face " + id() + ": has " + std::to_string(points.size()) +
                         " points; a face needs at least 3");
  surface = nullptr;
  if (!surface_id.empty()) {
    surface = s.find_surface(surface_id);
    if (!surface) d.error_once(loc(), "face " + id() + ": unknown surface '" + surface_id + "'");
  }
}

// ---- camera -------------------------------------------------------------------------
CameraNode::CameraNode(const slf::Statement& st, Diagnostics&)
    : Node(NodeKind::Camera, st.keyword, st.id, st.loc) {
  projection = read_scalar(st, "projection", 1.0);  // SLF_PERSPECTIVE
  frustum = read_vec(st, "frustum", 6, {-0.5, -0.5, -100.0, 0.5, 0.5, -0.01});
}
void CameraNode::collect_slots(SlotTable& t) {
  t.add(&projection);
  add_all(t, frustum);
}

// ---- light --------------------------------------------------------------------------
LightNode::LightNode(const slf::Statement& st, Diagnostics&)
    : Node(NodeKind::Light, st.keyword, st.id, st.loc) {
  type = read_scalar(st, "type", 0.0);  // SLF_AMBIENT
  color = read_vec(st, "color", 3, {1.0, 1.0, 1.0});
  deaddistance = read_scalar(st, "deaddistance", 1.0);
  falloff = read_scalar(st, "falloff", 0.0);
  angularfalloff = read_scalar(st, "angularfalloff", 1.0);
  angle = read_scalar(st, "angle", 30.0);
}
void LightNode::collect_slots(SlotTable& t) {
  for (Slot* s : {&type, &deaddistance, &falloff, &angularfalloff, &angle}) t.add(s);
  add_all(t, color);
}

// ---- window / viewport ---------------------------------------------------------------
WindowNode::WindowNode(const slf::Statement& st, Diagnostics&)
    : Node(NodeKind::Window, st.keyword, st.id, st.loc) {
  background = read_vec(st, "background", 3, {0.0, 0.0, 0.0});
  origin = read_vec(st, "origin", 2, {0.25, 0.25});
  size = read_vec(st, "size", 2, {0.5, 0.5});
  resize = read_scalar(st, "resize", 1.0);
  ratio = read_scalar(st, "ratio", 1.0);
}
void WindowNode::collect_slots(SlotTable& t) {
  add_all(t, background);
  add_all(t, origin);
  add_all(t, size);
  t.add(&resize);
  t.add(&ratio);
}

ViewportNode::ViewportNode(const slf::Statement& st, Diagnostics&)
    : Node(NodeKind::Viewport, st.keyword, st.id, st.loc) {
  window_id = positional_word(st, 0);
  origin = read_vec(st, "origin", 2, {0.0, 0.0});
  size = read_vec(st, "size", 2, {1.0, 1.0});
}
void ViewportNode::collect_slots(SlotTable& t) {
  add_all(t, origin);
  add_all(t, size);
}
void ViewportNode::resolve(Scene& s, Diagnostics& d) {
  window = s.find_window(window_id);
  if (!window)
    d.error_once(loc(), "viewport " + id() + ": unknown window '" + window_id + "'");
}

// ---- render -------------------------------------------------------------------------
Path parse_path(const std::string& text, SourceLoc loc) {
  Path p;
  p.text = text;
  p.loc = loc;
  size_t start = 0;
  while (start <= text.size()) {
    size_t dot = text.find('.', start);
    if (dot == std::string::npos) dot = text.size();
    p.parts.push_back(text.substr(start, dot - start));
    start = dot + 1;
  }
  return p;
}

RenderNode::RenderNode(const slf::Statement& st, Diagnostics& d)
    : Node(NodeKind::Render, st.keyword, st.id, st.loc) {
  // `render VIEWPORT CAMERA ROOT`: the parser stores the viewport as the id.
  viewport_id = st.id.empty() ? positional_word(st, 0) : st.id;
  size_t first = st.id.empty() ? 1 : 0;
  camera = parse_path(positional_word(st, first), positional_loc(st, first));
  root = parse_path(positional_word(st, first + 1), positional_loc(st, first + 1));
  if (camera.text.empty() || root.text.empty())
    d.error_once(st.loc, "render " + viewport_id + ": expected a camera path and a root path");
  for (const slf::Field* f : st.fields_named("light"))
    for (const slf::Arg& a : f->args)
      for (const slf::Scalar& s : a.elems) lights.push_back(parse_path(s.text, s.loc));
  tcltag = read_word(st, "tcltag");
}
void RenderNode::resolve(Scene& s, Diagnostics& d) {
  viewport = s.find_viewport(viewport_id);
  std::string what = "render " + viewport_id;
  if (!viewport) d.error_once(loc(), what + ": unknown viewport '" + viewport_id + "'");
  bool ok = viewport != nullptr;
  ok &= s.check_path(camera, what + " camera", d);
  ok &= s.check_path(root, what + " root", d);
  for (const Path& l : lights) ok &= s.check_path(l, what + " light", d);
  resolved_ok = ok;
}

}  // namespace slv::scene
