// What the renderer draws: the scene flattened, per window, into views (one per
// render statement) holding draw items in world space. Built by core/scene each
// frame; consumed by app/render. No GL here.
//
// Geometry is shared, not copied: a DrawItem points at a MeshBuffers owned by its
// node, and the renderer caches GPU buffers by MeshBuffers::id, re-uploading only when
// topology_version (indices) or geometry_version (positions/normals) changed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace slv::scene {

// Values are those of the SLF_ constants (spec 4.1).
enum class Shading : int { Inherit = 0, Wire = 1, Flat = 2, Gouraud = 3, Phong = 4 };
enum class Lod : int { Off = 0, Bound = 1, Edges = 2, Full = 3 };
enum class LightType : int { Ambient = 0, Directional = 1, Point = 2, Spot = 3 };

struct Material {
  glm::vec3 color{0.5f, 0.5f, 0.5f};
  float ka = 1.0f, kd = 1.0f, ks = 1.0f;  // reflectivity
  float exponent = 1.0f;
  float metallic = 0.0f;
};

// Triangulated geometry of one node in its own frame.
struct MeshBuffers {
  uint64_t id = 0;                // unique per buffer set, for the renderer's cache
  uint64_t topology_version = 0;  // bumps when `triangles`/`edges`/batches change
  uint64_t geometry_version = 0;  // bumps when positions/normals/colors change
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;     // per vertex (smooth); same size as positions
  std::vector<glm::vec4> colors;      // optional per-vertex colours (unlit overlays)
  std::vector<uint32_t> triangles;    // 3 indices per triangle (facets fan-triangulated)
  std::vector<uint32_t> edges;        // 2 indices per polygon edge (for WIRE and LOD EDGES)
  // Consecutive triangle ranges with their own surface (faces with a `surface` field).
  struct Batch {
    uint32_t first_triangle = 0, triangle_count = 0;
    int surface = -1;  // index into Frame::materials, -1 = the item's material
  };
  std::vector<Batch> batches;         // empty = one batch, the item's material
  glm::vec3 bbox_min{0.0f}, bbox_max{0.0f};
};

// Lines in world space (pairs of points): control meshes, boundary edges, Voronoi.
struct LineSet {
  std::vector<glm::vec3> points;  // 2 per segment
  glm::vec4 color{1.0f};
  float width_px = 1.0f;
  bool on_top = false;  // drawn without depth test (boundary highlight)
};

struct PointSet {
  std::vector<glm::vec3> points;
  glm::vec4 color{1.0f};
  float size_px = 6.0f;
};

// What an overlay is, so the viewer can toggle each kind.
enum class OverlayKind { ControlMesh, Boundary, Wireframe, Delaunay, Voronoi, Sites, Contours, Offsets, Normals, Other };

struct DrawItem {
  const MeshBuffers* mesh = nullptr;
  glm::mat4 model{1.0f};
  Material material;
  Shading shading = Shading::Flat;
  Lod lod = Lod::Full;
  bool solid = true;     // SLF_SOLID: back faces culled; SLF_HOLLOW: both sides lit
  bool unlit = false;    // use per-vertex colours as they are (Voronoi cones)
  std::string node_id;   // for picking and the overlay's scene tree
};

struct Overlay {
  OverlayKind kind = OverlayKind::Other;
  LineSet lines;
  PointSet points;
  glm::mat4 model{1.0f};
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
  std::vector<Overlay> overlays;
};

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
