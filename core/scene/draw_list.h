// What the renderer draws: the scene flattened, per window, into views (one per
// render statement) holding draw items in world space. Built by core/scene each
// frame; consumed by app/render. No GL here.
//
// Geometry is shared, not copied: a DrawItem points at a MeshBuffers owned by its
// node, and the renderer caches GPU buffers by MeshBuffers::id, re-uploading only when
// topology_version (indices) or geometry_version (positions/normals) changed.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/ext/matrix_double4x4.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "draw/draw_buffers.h"
#include "io/image.h"
#include "slf/flags.h"

namespace slv::scene {

class Node;

// The draw buffers live below the algorithms (draw/); the scene speaks of them by
// these names.
using draw::LineSet;
using draw::MeshBuffers;
using draw::Overlay;
using draw::OverlayKind;
using draw::PointSet;

// Values are those of the SLF_ constants (spec 4.1).
using slf::LightType;
using slf::Lod;
using slf::Shading;

// How a surface's bitmap is applied (spec 3.1, 11.1: SLF_TEXMAP 1, SLF_ENVMAP 2).
enum class TextureMode {
  None,
  Map,          // SLF_TEXMAP: the texel is the surface's colour at the vertices' (u, v)
  Environment,  // SLF_ENVMAP: a sphere map looked up by the reflected view direction
};

struct Material {
  glm::vec3 color{0.5f, 0.5f, 0.5f};
  float ka = 1.0f, kd = 1.0f, ks = 0.0f;  // reflectivity (the declared default, slf/schema.cpp)
  float exponent = 1.0f;
  float metallic = 0.0f;
  // The bitmap's pixels (shared by every surface on the same file; the renderer keys
  // its GPU copy by the pointer) and mode; none when the surface has no bitmap or it
  // could not be read.
  std::shared_ptr<const io::Image> texture;
  TextureMode texture_mode = TextureMode::None;
};

struct DrawItem {
  const MeshBuffers* mesh = nullptr;
  // A curve instead of a mesh (mesh is then nullptr): its segments, drawn unlit in
  // material.color with the thick-line path (SLIDE drew lines in the surface colour).
  const LineSet* lines = nullptr;
  glm::mat4 model{1.0f};
  Material material;
  Shading shading = Shading::Flat;
  Lod lod = Lod::Full;
  bool solid = true;     // SLF_SOLID: back faces culled; SLF_HOLLOW: both sides lit
  bool unlit = false;    // use per-vertex colours as they are (Voronoi cones)
  std::string node_id;   // for picking and the overlay's scene tree
};

struct Light {
  LightType type = LightType::Ambient;
  glm::vec3 color{1.0f};
  glm::vec3 position{0.0f};    // world; point and spot
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world; directional and spot (where it shines)
  float deaddistance = 1.0f, falloff = 0.0f, angularfalloff = 1.0f, angle_deg = 30.0f;
};

// One render statement: a viewport of a window, a camera, lights, what to draw.
struct View {
  // Viewport rectangle in window fractions, origin at the upper-left corner.
  float x = 0.0f, y = 0.0f, w = 1.0f, h = 1.0f;
  glm::mat4 view{1.0f};        // world -> camera (camera looks down -z)
  glm::vec3 eye{0.0f};         // world position of the camera
  // The camera's frustum as SLIDE gives it: x/y window on the plane at distance 1
  // (perspective) or in camera units (parallel); znear/zfar are distances along -z
  // (positive for perspective; a parallel camera may have a negative znear).
  bool perspective = true;
  float left = -0.5f, right = 0.5f, bottom = -0.5f, top = 0.5f;
  float znear = 0.01f, zfar = 100.0f;
  bool keep_ratio = true;  // window `ratio`: widen the frustum to the pixel aspect
  std::string tcltag;      // the render statement's crystal-ball tag, if any
  std::vector<Light> lights;
  std::vector<DrawItem> items;
  // What the view shows before flattening, for exports that keep the hierarchy
  // (export_rib.h): each root node with its world matrix.
  std::vector<std::pair<const Node*, glm::dmat4>> roots;
  std::vector<Overlay> overlays;
};

// The frustum's x/y window (left, right, bottom, top) as drawn in a viewport of the
// given pixel aspect (width / height): with keep_ratio, one axis widened about the
// centre so the picture is not stretched. The renderer and the scene exporters
// (core/export) frame the same picture through this.
struct FrustumWindow {
  float left, right, bottom, top;
};
FrustumWindow fitted_window(const View& v, float pixel_aspect);

// camera -> clip for a viewport of the given pixel aspect (width / height).
glm::mat4 projection_matrix(const View& v, float pixel_aspect);

struct WindowFrame {
  std::string id;
  glm::vec3 background{0.0f};
  int width_hint = 800, height_hint = 600;  // pixels, from the window statement
  float origin_x = 0.25f, origin_y = 0.25f;  // upper-left corner, fraction of the screen
  bool resize = true, ratio = true;
  std::vector<View> views;
};

struct Frame {
  std::vector<WindowFrame> windows;
  std::vector<Material> materials;  // surfaces referenced by MeshBuffers::Batch::surface
};

}  // namespace slv::scene
