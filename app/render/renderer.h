// Draws a scene::Frame (core/scene/draw_list.h) with OpenGL 3.3 core into whatever
// framebuffer is bound: a GLFW window, OSMesa's buffer or the EGL context's FBO.
//
//   Renderer r;  r.init(&err);              // once, with a context current
//   r.draw(frame.windows[0], frame, w, h, toggles);   // per frame
//   auto px = context::read_rgba(w, h);     // screenshot
//
// Per view: viewport + scissor from the view's rectangle (window fractions, origin
// upper-left), projection from scene::projection_matrix at the viewport's aspect,
// up to 8 lights, the items by shading and lod, then the overlays. Rendering goes
// through a 4x multisampled FBO that is resolved into the bound framebuffer (unless
// that one is already multisampled, as a window with GLFW_SAMPLES is).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <glm/vec4.hpp>

#include "render/gl_program.h"
#include "render/line_batch.h"
#include "render/mesh_cache.h"
#include "render/msaa_target.h"
#include "render/texture_cache.h"
#include "scene/draw_list.h"

namespace slv::render {

// What the viewer can switch on and off (keys w, c, b; the overlay's toggles).
struct RenderToggles {
  bool wireframe = false;       // every surface's edges over it, and Wireframe overlays
  bool control_meshes = true;   // OverlayKind::ControlMesh
  bool boundary = true;         // OverlayKind::Boundary
  bool normals = false;         // per-vertex normals of every surface, and Normals overlays
  bool delaunay = true;         // OverlayKind::Delaunay
  bool voronoi = true;          // OverlayKind::Voronoi
  bool sites = true;            // OverlayKind::Sites
  bool contours = true;         // OverlayKind::Contours
  bool offsets = true;          // OverlayKind::Offsets
  bool other = true;            // OverlayKind::Other
  int msaa_samples = 4;         // 0 or 1: no multisampling
  glm::vec4 wireframe_color{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 normals_color{0.2f, 0.4f, 1.0f, 1.0f};

  bool shows(scene::OverlayKind k) const;
};

struct RenderStats {
  uint64_t frame = 0;
  size_t views = 0, items = 0, triangles = 0, line_segments = 0, points = 0;
  size_t lights_ignored = 0;  // beyond the 8 a view can have
  int msaa_samples = 0;       // samples actually used this frame (0 = none)
};

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Compiles the programs; needs a current context with glad loaded. false and the
  // shader log on failure.
  bool init(std::string* error);
  // Draws one window's views into the currently bound framebuffer of fb_width x
  // fb_height pixels. `frame` supplies the materials that batches refer to.
  void draw(const scene::WindowFrame& window, const scene::Frame& frame, int fb_width,
            int fb_height, const RenderToggles& toggles);

  // Puts the last picture draw() made into the bound framebuffer again, without reading
  // the scene (a long evaluation is changing it): true if it could (same size, drawn
  // through the multisampled target), else it clears to black and returns false.
  bool show_last(int fb_width, int fb_height);

  const RenderStats& stats() const { return stats_; }
  const MeshCache& cache() const { return cache_; }
  const TextureCache& textures() const { return textures_; }
  // GPU copies of meshes not drawn for this many frames are freed (default 120).
  void set_max_idle_frames(uint64_t n) { max_idle_frames_ = n; }
  // Frees every GL object; call with the context still current before destroying it.
  void release();

 private:
  struct ViewState;
  void set_lights(const scene::View& v);
  // The material's uniforms, and its texture bound when the mesh can show it (a map
  // needs texture coordinates; an environment map needs none).
  void set_material(const scene::Material& m, bool has_texcoords);
  void draw_item(const scene::DrawItem& item, const scene::Frame& frame, const ViewState& vs);
  void draw_curve(const scene::DrawItem& item, const ViewState& vs);
  void draw_lines(const std::vector<glm::vec3>& pts, const glm::mat4& mvp, const glm::vec4& color,
                  float width_px, float depth_bias, const ViewState& vs);
  void draw_points(const std::vector<glm::vec3>& pts, const glm::mat4& mvp, const glm::vec4& color,
                   float size_px, const ViewState& vs);
  void draw_overlay(const scene::Overlay& o, const ViewState& vs, bool on_top_pass);
  void draw_wireframe(const scene::DrawItem& item, const ViewState& vs, const glm::vec4& color,
                      float depth_bias);
  void draw_normals(const scene::DrawItem& item, const ViewState& vs, const glm::vec4& color);

  GlProgram surface_, line_, point_;
  LineBatch batch_;
  MeshCache cache_;
  TextureCache textures_;
  MsaaTarget msaa_;
  RenderStats stats_;
  uint64_t frame_ = 0, max_idle_frames_ = 120;
  bool ready_ = false;
  bool last_through_msaa_ = false;  // the last draw() left its picture in msaa_
};

}  // namespace slv::render
