#include "render/renderer.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

namespace slv::render {

using scene::Lod;
using scene::OverlayKind;
using scene::Shading;

namespace {

// Depth pulled towards the viewer (NDC units) so that edges drawn over their own
// surface win the depth test without z-fighting.
constexpr float kOverlayDepthBias = 4e-4f;
constexpr int kMaxLights = 8;
constexpr size_t kMaxNormals = 250000;  // beyond this the normals toggle subsamples

int surface_mode(const scene::DrawItem& it, bool has_normals) {
  if (it.unlit) return 3;
  switch (it.shading) {
    case Shading::Gouraud: return has_normals ? 1 : 0;
    case Shading::Phong: return has_normals ? 2 : 0;
    default: return 0;  // FLAT (and an unresolved INHERIT, which means FLAT: spec 11.5)
  }
}

}  // namespace

bool RenderToggles::shows(OverlayKind k) const {
  switch (k) {
    case OverlayKind::ControlMesh: return control_meshes;
    case OverlayKind::Boundary: return boundary;
    case OverlayKind::Wireframe: return wireframe;
    case OverlayKind::Delaunay: return delaunay;
    case OverlayKind::Voronoi: return voronoi;
    case OverlayKind::Sites: return sites;
    case OverlayKind::Contours: return contours;
    case OverlayKind::Offsets: return offsets;
    case OverlayKind::Normals: return normals;
    case OverlayKind::Other: return other;
  }
  return true;
}

struct Renderer::ViewState {
  glm::mat4 view_proj{1.0f};
  glm::vec2 viewport_px{1.0f};
  const RenderToggles* toggles = nullptr;
};

Renderer::Renderer() = default;
Renderer::~Renderer() = default;

bool Renderer::init(std::string* error) {
  if (!glCreateProgram) {
    if (error) *error = "renderer: OpenGL is not loaded (no current context?)";
    return false;
  }
  if (!surface_.build({"lighting.glsl", "surface.vert.glsl"}, {},
                      {"lighting.glsl", "surface.frag.glsl"}, error))
    return false;
  if (!line_.build({"line.vert.glsl"}, {"line.geom.glsl"}, {"color.frag.glsl"}, error)) return false;
  if (!point_.build({"line.vert.glsl"}, {"point.geom.glsl"}, {"point.frag.glsl"}, error)) return false;
  ready_ = true;
  return true;
}

void Renderer::release() {
  cache_.clear();
  textures_.clear();
  msaa_.release();
  batch_.release();
  ready_ = false;
}

void Renderer::set_lights(const scene::View& v) {
  GLint type[kMaxLights] = {};
  glm::vec3 color[kMaxLights], pos[kMaxLights], dir[kMaxLights];
  glm::vec4 param[kMaxLights];
  int n = 0;
  for (const scene::Light& l : v.lights) {
    if (n == kMaxLights) {
      ++stats_.lights_ignored;
      continue;
    }
    type[n] = static_cast<GLint>(l.type);
    color[n] = l.color;
    pos[n] = l.position;
    float len = glm::length(l.direction);
    dir[n] = len > 1e-12f ? l.direction / len : glm::vec3(0.0f, 0.0f, -1.0f);
    float angle = std::clamp(l.angle_deg, 0.0f, 180.0f);
    param[n] = glm::vec4(std::max(l.deaddistance, 0.0f), std::max(l.falloff, 0.0f),
                         std::max(l.angularfalloff, 0.0f), std::cos(glm::radians(angle)));
    ++n;
  }
  glUniform1i(surface_.loc("u_num_lights"), n);
  if (n == 0) return;
  glUniform1iv(surface_.loc("u_light_type"), n, type);
  glUniform3fv(surface_.loc("u_light_color"), n, glm::value_ptr(color[0]));
  glUniform3fv(surface_.loc("u_light_pos"), n, glm::value_ptr(pos[0]));
  glUniform3fv(surface_.loc("u_light_dir"), n, glm::value_ptr(dir[0]));
  glUniform4fv(surface_.loc("u_light_param"), n, glm::value_ptr(param[0]));
}

void Renderer::set_material(const scene::Material& m, bool has_texcoords) {
  glUniform3fv(surface_.loc("u_mat_color"), 1, glm::value_ptr(m.color));
  glUniform4f(surface_.loc("u_mat_k"), m.ka, m.kd, m.ks, m.exponent);
  glUniform1f(surface_.loc("u_mat_metallic"), std::clamp(m.metallic, 0.0f, 1.0f));
  int tex_mode = 0;
  if (m.texture && (m.texture_mode == scene::TextureMode::Environment ||
                    (m.texture_mode == scene::TextureMode::Map && has_texcoords))) {
    if (const GLuint id = textures_.get(m.texture, frame_)) {
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, id);
      tex_mode = m.texture_mode == scene::TextureMode::Map ? 1 : 2;
    }
  }
  glUniform1i(surface_.loc("u_tex_mode"), tex_mode);
}

void Renderer::draw_lines(const std::vector<glm::vec3>& pts, const glm::mat4& mvp,
                          const glm::vec4& color, float width_px, float depth_bias,
                          const ViewState& vs) {
  if (pts.size() < 2) return;
  line_.use();
  glUniformMatrix4fv(line_.loc("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform2fv(line_.loc("u_viewport_px"), 1, glm::value_ptr(vs.viewport_px));
  glUniform1f(line_.loc("u_width_px"), std::clamp(width_px, 0.5f, 256.0f));
  glUniform1f(line_.loc("u_depth_bias"), depth_bias);
  glUniform4fv(line_.loc("u_color"), 1, glm::value_ptr(color));
  batch_.draw(pts, GL_LINES);
  stats_.line_segments += pts.size() / 2;
}

void Renderer::draw_points(const std::vector<glm::vec3>& pts, const glm::mat4& mvp,
                           const glm::vec4& color, float size_px, const ViewState& vs) {
  if (pts.empty()) return;
  point_.use();
  glUniformMatrix4fv(point_.loc("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform2fv(point_.loc("u_viewport_px"), 1, glm::value_ptr(vs.viewport_px));
  glUniform1f(point_.loc("u_size_px"), std::clamp(size_px, 1.0f, 256.0f));
  glUniform1f(point_.loc("u_depth_bias"), kOverlayDepthBias);
  glUniform4fv(point_.loc("u_color"), 1, glm::value_ptr(color));
  batch_.draw(pts, GL_POINTS);
  stats_.points += pts.size();
}

void Renderer::draw_wireframe(const scene::DrawItem& item, const ViewState& vs,
                              const glm::vec4& color, float depth_bias) {
  const GpuMesh& g = cache_.get(*item.mesh, frame_);
  if (g.edge_index_count == 0) return;
  line_.use();
  glm::mat4 mvp = vs.view_proj * item.model;
  glUniformMatrix4fv(line_.loc("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform2fv(line_.loc("u_viewport_px"), 1, glm::value_ptr(vs.viewport_px));
  glUniform1f(line_.loc("u_width_px"), 1.0f);
  glUniform1f(line_.loc("u_depth_bias"), depth_bias);
  glUniform4fv(line_.loc("u_color"), 1, glm::value_ptr(color));
  glBindVertexArray(g.vao_edge);
  glDrawElements(GL_LINES, static_cast<GLsizei>(g.edge_index_count), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  stats_.line_segments += g.edge_index_count / 2;
}

void Renderer::draw_normals(const scene::DrawItem& item, const ViewState& vs,
                            const glm::vec4& color) {
  const scene::MeshBuffers& m = *item.mesh;
  if (m.normals.size() != m.positions.size() || m.positions.empty()) return;
  float len = 0.05f * glm::length(m.bbox_max - m.bbox_min);
  if (!(len > 0.0f)) len = 0.05f;
  size_t step = std::max<size_t>(1, m.positions.size() / kMaxNormals);
  std::vector<glm::vec3> pts;
  pts.reserve(2 * (m.positions.size() / step + 1));
  for (size_t i = 0; i < m.positions.size(); i += step) {
    pts.push_back(m.positions[i]);
    pts.push_back(m.positions[i] + len * m.normals[i]);
  }
  draw_lines(pts, vs.view_proj * item.model, color, 1.0f, 0.0f, vs);
}

void Renderer::draw_curve(const scene::DrawItem& item, const ViewState& vs) {
  const scene::LineSet& l = *item.lines;
  if (l.points.size() < 2) return;
  const glm::vec4 color(item.material.color, 1.0f);
  if (item.lod == Lod::Bound) {
    glm::vec3 lo(l.points[0]), hi(l.points[0]);
    for (const glm::vec3& p : l.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    draw_lines(box_edges(lo, hi), vs.view_proj * item.model, color, 1.0f, 0.0f, vs);
  } else {
    draw_lines(l.points, vs.view_proj * item.model, color, l.width_px, 0.0f, vs);
  }
  ++stats_.items;
}

void Renderer::draw_item(const scene::DrawItem& item, const scene::Frame& frame,
                         const ViewState& vs) {
  if (item.lod == Lod::Off) return;
  if (item.lines) {  // a curve: unlit lines in its surface colour
    draw_curve(item, vs);
    return;
  }
  if (!item.mesh) return;
  const scene::MeshBuffers& m = *item.mesh;
  const glm::vec4 line_color(item.material.color, 1.0f);
  if (item.lod == Lod::Bound) {
    draw_lines(box_edges(m.bbox_min, m.bbox_max), vs.view_proj * item.model, line_color, 1.0f,
               0.0f, vs);
    ++stats_.items;
    return;
  }
  if (m.positions.empty()) return;
  if (item.lod == Lod::Edges || item.shading == Shading::Wire) {
    draw_wireframe(item, vs, line_color, 0.0f);
    ++stats_.items;
    return;
  }
  const GpuMesh& g = cache_.get(m, frame_);
  if (g.triangle_index_count == 0) return;
  surface_.use();
  const int mode = surface_mode(item, g.has_normals);
  glUniform1i(surface_.loc("u_mode"), mode);
  glUniformMatrix4fv(surface_.loc("u_model"), 1, GL_FALSE, glm::value_ptr(item.model));
  glm::mat3 nm = glm::inverseTranspose(glm::mat3(item.model));
  glUniformMatrix3fv(surface_.loc("u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(nm));
  glUniformMatrix4fv(surface_.loc("u_view_proj"), 1, GL_FALSE, glm::value_ptr(vs.view_proj));
  // Constant attribute values stand in for arrays the mesh does not have.
  if (!g.has_colors) glVertexAttrib4f(2, item.material.color.r, item.material.color.g,
                                      item.material.color.b, 1.0f);
  if (!g.has_normals) glVertexAttrib3f(1, 0.0f, 0.0f, 1.0f);
  if (!g.has_texcoords) glVertexAttrib2f(3, 0.0f, 0.0f);
  // A mirroring transform turns counter-clockwise front faces clockwise.
  glFrontFace(glm::determinant(glm::mat3(item.model)) < 0.0f ? GL_CW : GL_CCW);
  if (item.solid && !item.unlit) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  // FLAT lights whole facets: their normals in a buffer texture on unit 1.
  GLuint facets = 0;
  if (mode == 0 && !item.unlit && m.facet_triangles.size() > 0) facets = cache_.facet_normals(m);
  glUniform1i(surface_.loc("u_facet_mode"), facets ? 1 : 0);
  glUniform1i(surface_.loc("u_triangle_base"), 0);
  if (facets) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, facets);
    glActiveTexture(GL_TEXTURE0);
  }
  glBindVertexArray(g.vao_tri);
  const size_t total_tris = g.triangle_index_count / 3;
  if (m.batches.empty()) {
    set_material(item.material, g.has_texcoords);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(g.triangle_index_count), GL_UNSIGNED_INT,
                   nullptr);
    stats_.triangles += total_tris;
  } else {
    for (const scene::MeshBuffers::Batch& b : m.batches) {
      if (b.first_triangle >= total_tris) continue;
      size_t count = std::min<size_t>(b.triangle_count, total_tris - b.first_triangle);
      const bool own = b.surface >= 0 && static_cast<size_t>(b.surface) < frame.materials.size();
      set_material(own ? frame.materials[static_cast<size_t>(b.surface)] : item.material, g.has_texcoords);
      glUniform1i(surface_.loc("u_triangle_base"), static_cast<GLint>(b.first_triangle));
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count * 3), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<uintptr_t>(b.first_triangle) * 3 *
                                                   sizeof(uint32_t)));
      stats_.triangles += count;
    }
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  ++stats_.items;
}

void Renderer::draw_overlay(const scene::Overlay& o, const ViewState& vs, bool on_top_pass) {
  if (!vs.toggles->shows(o.kind)) return;
  const glm::mat4 mvp = vs.view_proj * o.model;
  // The boundary highlight lies on control-mesh edges too: a larger pull wins it the tie.
  const float bias = o.kind == scene::OverlayKind::Boundary ? 2.0f * kOverlayDepthBias : kOverlayDepthBias;
  if (o.lines.on_top == on_top_pass)
    draw_lines(o.lines.points, mvp, o.lines.color, o.lines.width_px, on_top_pass ? 0.0f : bias, vs);
  if (!on_top_pass) draw_points(o.points.points, mvp, o.points.color, o.points.size_px, vs);
}

bool Renderer::show_last(int fb_width, int fb_height) {
  GLint dst = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &dst);
  if (ready_ && last_through_msaa_ && msaa_.holds(fb_width, fb_height)) {
    msaa_.resolve_to(static_cast<GLuint>(dst));
    return true;
  }
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb_width, fb_height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  return false;
}

void Renderer::draw(const scene::WindowFrame& window, const scene::Frame& frame, int fb_width,
                    int fb_height, const RenderToggles& toggles) {
  stats_ = RenderStats{};
  stats_.frame = ++frame_;
  if (!ready_ || fb_width <= 0 || fb_height <= 0) return;

  // Draw into a multisampled FBO and resolve into the caller's framebuffer, unless
  // that one already has samples (blits between different sample counts are errors).
  GLint dst = 0, dst_samples = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &dst);
  glGetIntegerv(GL_SAMPLE_BUFFERS, &dst_samples);
  const bool msaa = toggles.msaa_samples > 1 && dst_samples == 0 &&
                    msaa_.ensure(fb_width, fb_height, toggles.msaa_samples);
  if (msaa) {
    msaa_.bind();
    stats_.msaa_samples = msaa_.samples();
  }

  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glViewport(0, 0, fb_width, fb_height);
  glClearColor(window.background.r, window.background.g, window.background.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  for (const scene::View& v : window.views) {
    // Window fractions with the origin upper-left -> GL pixels with the origin lower-left.
    auto px = [](float f, int n) {
      return std::clamp(static_cast<int>(std::lround(static_cast<double>(f) * n)), 0, n);
    };
    if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.w) && std::isfinite(v.h)))
      continue;
    int x0 = px(v.x, fb_width), x1 = px(v.x + v.w, fb_width);
    int top = px(v.y, fb_height), bottom = px(v.y + v.h, fb_height);
    int w = x1 - x0, h = bottom - top;
    if (w <= 0 || h <= 0) continue;
    glViewport(x0, fb_height - bottom, w, h);
    glScissor(x0, fb_height - bottom, w, h);
    glClear(GL_DEPTH_BUFFER_BIT);
    ++stats_.views;

    ViewState vs;
    vs.view_proj = scene::projection_matrix(v, static_cast<float>(w) / static_cast<float>(h)) * v.view;
    vs.viewport_px = glm::vec2(static_cast<float>(w), static_cast<float>(h));
    vs.toggles = &toggles;

    surface_.use();
    set_lights(v);
    glUniform3fv(surface_.loc("u_eye"), 1, glm::value_ptr(v.eye));
    // The camera's +z axis in world space: the infinite viewer's direction (lighting.glsl).
    const glm::vec3 view_dir = glm::normalize(glm::vec3(glm::inverse(v.view)[2]));
    glUniform3fv(surface_.loc("u_view_dir"), 1, glm::value_ptr(view_dir));
    const glm::mat3 view_rot(v.view);
    glUniformMatrix3fv(surface_.loc("u_view_rot"), 1, GL_FALSE, glm::value_ptr(view_rot));
    glUniform1i(surface_.loc("u_tex"), 0);
    glUniform1i(surface_.loc("u_facet_normals"), 1);
    for (const scene::DrawItem& it : v.items) draw_item(it, frame, vs);

    glEnable(GL_BLEND);  // overlay colours may be translucent
    if (toggles.wireframe)
      for (const scene::DrawItem& it : v.items)
        if (it.mesh && it.lod == Lod::Full && it.shading != Shading::Wire && !it.mesh->positions.empty())
          draw_wireframe(it, vs, toggles.wireframe_color, kOverlayDepthBias);
    if (toggles.normals)
      for (const scene::DrawItem& it : v.items)
        if (it.mesh && it.lod == Lod::Full) draw_normals(it, vs, toggles.normals_color);
    for (const scene::Overlay& o : v.overlays) draw_overlay(o, vs, false);
    glDisable(GL_DEPTH_TEST);  // on_top lines (boundary highlight) ignore depth
    for (const scene::Overlay& o : v.overlays) draw_overlay(o, vs, true);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
  }
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb_width, fb_height);
  if (msaa) msaa_.resolve_to(static_cast<GLuint>(dst));
  last_through_msaa_ = msaa;
  glUseProgram(0);
  cache_.collect(frame_, max_idle_frames_);
  textures_.collect(frame_, max_idle_frames_);
}

}  // namespace slv::render
