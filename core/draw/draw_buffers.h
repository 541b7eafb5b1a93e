// The buffers a node hands to the renderer, in the node's own frame: triangulated
// surfaces (MeshBuffers), lines and points (overlays). Plain data, no GL: the
// tessellator (tessellate.h) writes them, the scene places them (scene/draw_list.h),
// app/render uploads them.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace slv::draw {

// Triangulated geometry of one node in its own frame.
struct MeshBuffers {
  uint64_t id = 0;                // unique per buffer set, for the renderer's cache
  uint64_t topology_version = 0;  // bumps when `triangles`/`edges`/batches change
  uint64_t geometry_version = 0;  // bumps when positions/normals/colors change
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;     // per vertex (smooth); same size as positions
  std::vector<glm::vec4> colors;      // optional per-vertex colours (unlit overlays)
  // Optional texture coordinates (u, v), per vertex. They change only with the
  // topology (a rebuild), so the renderer uploads them with the indices.
  std::vector<glm::vec2> texcoords;
  std::vector<uint32_t> triangles;    // 3 indices per triangle (facets fan-triangulated)
  // Per facet, in triangle order: how many consecutive triangles it was cut into, so
  // FLAT shading can light a whole facet with one normal (a non-planar quad is one
  // colour, as in SLIDE, not two). Changes with the topology only; may be empty (then
  // each triangle is shaded by its own plane).
  std::vector<uint32_t> facet_triangles;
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

struct Overlay {
  OverlayKind kind = OverlayKind::Other;
  LineSet lines;
  PointSet points;
  glm::mat4 model{1.0f};
};

}  // namespace slv::draw
