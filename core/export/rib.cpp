#include "export/rib.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/matrix.hpp>

#include "quadedge/builder.h"
#include "scene/container_node.h"
#include "scene/instances.h"
#include "scene/node.h"
#include "scene/nodes/subdivision.h"
#include "scene/scene.h"

namespace slv::exporter {

using namespace scene;

namespace {

// Doubles with 9 significant digits, floats (the draw buffers, materials, the view)
// with 7: all a float holds, without "0.200000003" for 0.2.
std::string num(double v, int digits = 9) {
  if (!std::isfinite(v)) v = 0.0;  // RIB has no inf/nan; a degenerate value reads as 0
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
std::string num(float v) { return num(double(v), 7); }

// SLIDE's sharpness SLF_INFINITY is 1e30; RenderMan renderers take 10 and above as
// infinitely sharp.
float rib_sharpness(float s) { return std::min(s, 10.0f); }

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

class RibWriter {
 public:
  RibWriter(const Scene& scene, const Frame& frame, std::ostream& out) : scene_(scene), frame_(frame), out_(out) {}

  void camera(const WindowFrame& w, const View& v, const RibOptions& o) {
    const int width = o.width > 0 ? o.width : w.width_hint, height = o.height > 0 ? o.height : w.height_hint;
    line("##RenderMan RIB");
    line("# written by slideview: window " + w.id + ", the frame as it was drawn");
    line("version 3.03");
    line("Display " + quoted(o.display) + " \"file\" \"rgba\"");
    line("Format " + std::to_string(width) + " " + std::to_string(height) + " 1");
    // The frustum the viewer draws, read back from its projection (which widens it to
    // the picture's aspect as the window's `ratio` asks).
    const glm::mat4 p = projection_matrix(v, float(width) / float(std::max(1, height)));
    const float sx = 1.0f / p[0][0], sy = 1.0f / p[1][1];
    if (v.perspective) {
      // At fov 90 the screen window is the frustum's rectangle at distance 1.
      const float cx = p[2][0] * sx, cy = p[2][1] * sy;
      line("Projection \"perspective\" \"fov\" [90]");
      line("ScreenWindow " + num(cx - sx) + " " + num(cx + sx) + " " + num(cy - sy) + " " + num(cy + sy));
    } else {
      const float cx = -p[3][0] * sx, cy = -p[3][1] * sy;
      line("Projection \"orthographic\"");
      line("ScreenWindow " + num(cx - sx) + " " + num(cx + sx) + " " + num(cy - sy) + " " + num(cy + sy));
    }
    // RenderMan needs 0 < near < far; a parallel camera may have its near plane
    // behind the eye (it then clips at a small distance instead).
    const float znear = std::max(v.znear, 1e-4f), zfar = std::max(v.zfar, znear * 2);
    line("Clipping " + num(znear) + " " + num(zfar));
    line("Imager \"background\" \"bgcolor\" [" + vec(w.background) + "]");
    line("Scale 1 1 -1  # RenderMan's camera looks down +z");
    line("ConcatTransform " + matrix(v.view));
  }

  void world(const View& v) {
    line("WorldBegin");
    ++depth_;
    int id = 0;
    for (const Light& l : v.lights) light(l, ++id);
    for (const auto& [node, m] : v.roots) {
      open("AttributeBegin");
      line("ConcatTransform " + matrix(m));
      walk(node, 0);
      close("AttributeEnd");
    }
    --depth_;
    line("WorldEnd");
  }

 private:
  void light(const Light& l, int id) {
    const std::string head = "LightSource ";
    const std::string c = "\"lightcolor\" [" + vec(l.color) + "]";
    switch (l.type) {
      case LightType::Ambient:
        line(head + "\"ambientlight\" " + std::to_string(id) + " \"intensity\" [1] " + c);
        break;
      case LightType::Directional:
        line(head + "\"distantlight\" " + std::to_string(id) + " \"intensity\" [1] " + c + " \"from\" [0 0 0] \"to\" [" +
             vec(l.direction) + "]");
        break;
      case LightType::Point:
        line("# SLIDE point light: deaddistance " + num(l.deaddistance) + ", falloff " + num(l.falloff) +
             " (the standard pointlight falls off with the inverse square)");
        line(head + "\"pointlight\" " + std::to_string(id) + " \"intensity\" [1] " + c + " \"from\" [" + vec(l.position) +
             "]");
        break;
      case LightType::Spot:
        line(head + "\"spotlight\" " + std::to_string(id) + " \"intensity\" [1] " + c + " \"from\" [" + vec(l.position) +
             "] \"to\" [" + vec(l.position + l.direction) + "] \"coneangle\" [" +
             num(glm::radians(l.angle_deg)) + "] \"conedeltaangle\" [0.05] \"beamdistribution\" [" +
             num(l.angularfalloff) + "]");
        break;
    }
  }

  void walk(const Node* n, int depth) {
    if (!n || !n->is_geometry() || depth > kMaxInstanceDepth) return;
    const auto& g = static_cast<const GeometryNode&>(*n);
    if (std::find(path_.begin(), path_.end(), &g) != path_.end()) return;  // a cycle (reported by refresh)
    if (g.common.lod.as_int() == 0) return;                                 // SLF_OFF
    path_.push_back(&g);
    open("AttributeBegin  # " + g.keyword() + " " + g.id());
    line("Attribute \"identifier\" \"name\" [" + quoted(g.id()) + "]");
    verbatim(g.rib_text(true));
    surface(g.common.surface);
    if (g.draws_instances()) {
      for (const Instance& in : g.instance_list()->items) {
        open("AttributeBegin  # instance " + in.id);
        line("ConcatTransform " + matrix(in.matrix()));
        surface(in.surface());
        walk(in.target, depth + 1);
        close("AttributeEnd");
      }
    } else {
      geometry(g);
    }
    verbatim(g.rib_text(false));
    close("AttributeEnd");
    path_.pop_back();
  }

  void surface(const Slot& s) {
    if (s.text.empty()) return;
    const int idx = scene_.surface_index(s.text);
    if (idx < 0 || size_t(idx) >= frame_.materials.size()) return;
    material(frame_.materials[size_t(idx)]);
  }

  void material(const Material& m) {
    line("Color [" + vec(m.color) + "]");
    line("Surface \"plastic\" \"Ka\" [" + num(m.ka) + "] \"Kd\" [" + num(m.kd) + "] \"Ks\" [" + num(m.ks) +
         "] \"roughness\" [" + num(1.0f / std::max(1.0f, m.exponent)) + "]");
  }

  void geometry(const GeometryNode& g) {
    if (g.kind() == NodeKind::Subdivision) {
      const auto& s = static_cast<const SubdivisionNode&>(g);
      if (s.scheme() == algo::Scheme::CatmullClark || s.scheme() == algo::Scheme::Loop) {
        subdivision_mesh(s);
        return;
      }
    }
    const GeometryOutput& out = g.output();
    if (out.draw_surface && !out.buffers.positions.empty()) {
      const MeshBuffers& b = out.buffers;
      if (b.batches.empty()) {
        polygons(b, 0, uint32_t(b.triangles.size() / 3));
      } else {
        for (const MeshBuffers::Batch& batch : b.batches) {
          open("AttributeBegin");
          if (batch.surface >= 0 && size_t(batch.surface) < frame_.materials.size())
            material(frame_.materials[size_t(batch.surface)]);
          polygons(b, batch.first_triangle, batch.triangle_count);
          close("AttributeEnd");
        }
      }
    }
    if (!out.lines.points.empty()) curves(out.lines);
  }

  // Triangles [first, first + count) as PointsPolygons over just the vertices they use.
  void polygons(const MeshBuffers& b, uint32_t first, uint32_t count) {
    if (count == 0) return;
    std::unordered_map<uint32_t, uint32_t> local;
    std::vector<uint32_t> used, idx;
    idx.reserve(size_t(count) * 3);
    for (size_t t = first; t < size_t(first) + count && 3 * t + 2 < b.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = b.triangles[3 * t + k];
        auto [it, fresh] = local.try_emplace(v, uint32_t(used.size()));
        if (fresh) used.push_back(v);
        idx.push_back(it->second);
      }
    std::string s = "PointsPolygons [";
    for (size_t f = 0; f < idx.size() / 3; ++f) s += f ? " 3" : "3";
    s += "] [" + join(idx) + "] \"P\" [";
    for (size_t i = 0; i < used.size(); ++i) s += (i ? " " : "") + vec(b.positions[used[i]]);
    s += "]";
    if (b.normals.size() == b.positions.size()) {
      s += " \"N\" [";
      for (size_t i = 0; i < used.size(); ++i) s += (i ? " " : "") + vec(b.normals[used[i]]);
      s += "]";
    }
    if (b.texcoords.size() == b.positions.size()) {
      s += " \"st\" [";
      for (size_t i = 0; i < used.size(); ++i) {
        const glm::vec2 t = b.texcoords[used[i]];
        s += (i ? " " : "") + num(t.x) + " " + num(1.0f - t.y);  // RenderMan's t runs down the image
      }
      s += "]";
    }
    line(s);
  }

  void subdivision_mesh(const SubdivisionNode& s) {
    const qe::PolygonSoup soup = qe::mesh_to_soup(s.control());
    if (soup.facet_count() == 0) return;
    std::vector<uint32_t> nverts;
    for (size_t f = 0; f < soup.facet_count(); ++f) nverts.push_back(soup.facet_start[f + 1] - soup.facet_start[f]);
    // Tags: a crease per sharp edge (2 ints, 1 float), a corner per sharp vertex (1, 1),
    // interpolateboundary when the node asks for it (no arguments, RiSpec 3.2).
    std::vector<std::string> tags;
    std::vector<uint32_t> nargs, ints;
    std::vector<float> floats;
    for (const qe::EdgeTag& e : soup.edge_tags) {
      tags.push_back("\"crease\"");
      nargs.insert(nargs.end(), {2, 1});
      ints.insert(ints.end(), {e.v0, e.v1});
      floats.push_back(rib_sharpness(e.sharpness));
    }
    for (size_t v = 0; v < soup.vertex_sharpness.size(); ++v) {
      const bool corner = v < soup.vertex_corner.size() && soup.vertex_corner[v];
      const float sharp = corner ? 10.0f : soup.vertex_sharpness[v];
      if (!(sharp > 0)) continue;
      tags.push_back("\"corner\"");
      nargs.insert(nargs.end(), {1, 1});
      ints.push_back(uint32_t(v));
      floats.push_back(rib_sharpness(sharp));
    }
    if (s.boundary() != algo::BoundaryInterpolation::None) {
      tags.push_back("\"interpolateboundary\"");
      nargs.insert(nargs.end(), {0, 0});
    }
    std::string t;
    for (size_t i = 0; i < tags.size(); ++i) t += (i ? " " : "") + tags[i];
    std::string fl;
    for (size_t i = 0; i < floats.size(); ++i) fl += (i ? " " : "") + num(floats[i]);
    std::string p;
    for (size_t i = 0; i < soup.positions.size(); ++i) p += (i ? " " : "") + vec(soup.positions[i]);
    line(std::string("SubdivisionMesh ") + (s.scheme() == algo::Scheme::Loop ? "\"loop\"" : "\"catmull-clark\"") +
         " [" + join(nverts) + "] [" + join(soup.facet_vertices) + "] [" + t + "] [" + join(nargs) + "] [" +
         join(ints) + "] [" + fl + "] \"P\" [" + p + "]");
  }

  void curves(const LineSet& l) {
    const size_t n = l.points.size() / 2;
    std::string counts, p;
    for (size_t i = 0; i < n; ++i) {
      counts += i ? " 2" : "2";
      p += (i ? " " : "") + vec(l.points[2 * i]) + " " + vec(l.points[2 * i + 1]);
    }
    line("Curves \"linear\" [" + counts + "] \"nonperiodic\" \"P\" [" + p + "] \"constantwidth\" [0.005]");
  }

  // The scene's own RIB text, a line at a time at the current indentation.
  void verbatim(const std::string& text) {
    if (text.empty()) return;
    size_t at = 0;
    while (at <= text.size()) {
      const size_t nl = text.find('\n', at);
      const std::string l = text.substr(at, nl == std::string::npos ? std::string::npos : nl - at);
      if (!l.empty()) line(l);
      if (nl == std::string::npos) break;
      at = nl + 1;
    }
  }

  template <class T>
  static std::string join(const std::vector<T>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + std::to_string(v[i]);
    return s;
  }
  template <class V>
  static std::string vec(const V& v) {
    return num(v.x) + " " + num(v.y) + " " + num(v.z);
  }
  // RenderMan matrices act on row vectors: glm's column-major storage is that order.
  template <class M>
  static std::string matrix(const M& m) {
    std::string s = "[";
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) s += (c || r ? " " : "") + num(m[c][r]);
    return s + "]";
  }

  void line(const std::string& s) { out_ << std::string(size_t(2 * depth_), ' ') << s << '\n'; }
  void open(const std::string& s) {
    line(s);
    ++depth_;
  }
  void close(const std::string& s) {
    --depth_;
    line(s);
  }

  const Scene& scene_;
  const Frame& frame_;
  std::ostream& out_;
  int depth_ = 0;
  std::vector<const GeometryNode*> path_;
};

}  // namespace

bool write_rib(const Scene& scene, const Frame& frame, const RibOptions& options, std::ostream& out,
               std::string* error) {
  if (options.window >= frame.windows.size() || options.view >= frame.windows[options.window].views.size()) {
    if (error) *error = "the frame has no view to export (window " + std::to_string(options.window) + ", view " +
                        std::to_string(options.view) + ")";
    return false;
  }
  const WindowFrame& w = frame.windows[options.window];
  RibWriter rib(scene, frame, out);
  rib.camera(w, w.views[options.view], options);
  rib.world(w.views[options.view]);
  if (!out) {
    if (error) *error = "write error";
    return false;
  }
  return true;
}

}  // namespace slv::exporter
