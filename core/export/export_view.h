// What a scene export writes: one view of a flattened frame (scene/draw_list.h), the
// first of its first window as the screenshot shows it, with the camera's window
// fitted to the picture's aspect the way the renderer fits it, the materials made
// unique, and every drawn surface as an item with its world matrix.
//
// Exported: the surfaces of draw items with a mesh (whatever their lod or WIRE
// shading: a file is about the geometry) and their surfaces, per batch; the curves
// (draw items of lines, in their surface's colour) where the format has lines (glTF,
// OBJ). Not exported: overlays (control meshes, boundaries, Voronoi lines, sites),
// which the viewer's toggles show or hide, and texture images except in glTF
// (texture coordinates are, everywhere but STL).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/draw_list.h"

namespace slv::exporter {

struct ExportCamera {
  bool perspective = true;
  glm::dmat4 to_world{1.0};  // camera -> world; the camera looks down its -z, +y up
  // The fitted window: on the plane at distance 1 (perspective) or in camera units
  // (parallel); znear/zfar are distances along -z, as in scene::View.
  double left = -0.5, right = 0.5, bottom = -0.5, top = 0.5;
  double znear = 0.01, zfar = 100.0;
  glm::dvec3 eye() const { return glm::dvec3(to_world[3]); }
  glm::dvec3 axis(int i) const { return glm::dvec3(to_world[i]); }  // camera x, y, z in world
};

struct ExportItem {
  std::string name;  // the node's id, made unique in the export ("oDemo", "oDemo.2")
  const draw::MeshBuffers* mesh = nullptr;
  glm::dmat4 model{1.0};
  bool smooth = false;  // GOURAUD/PHONG: the per-vertex normals; FLAT: facet planes
  bool solid = true;    // SLF_SOLID (back faces culled); SLF_HOLLOW: both sides shown
  // Consecutive triangle ranges with one material each (ExportView::materials).
  struct Part {
    uint32_t first_triangle = 0, triangle_count = 0;
    int material = 0;
  };
  std::vector<Part> parts;
  bool has_normals() const { return mesh->normals.size() == mesh->positions.size(); }
  bool has_texcoords() const { return !mesh->texcoords.empty() && mesh->texcoords.size() == mesh->positions.size(); }
  size_t triangle_count() const;
  // Triangle t's corner k as an index into the mesh's vertices (range-checked by
  // pick_view: every triangle of every part indexes an existing vertex).
  uint32_t corner(size_t t, int k) const { return mesh->triangles[3 * t + static_cast<size_t>(k)]; }
  bool mirrors() const;  // the matrix turns counter-clockwise triangles clockwise
};

// A curve: segments (pairs of points) in its own frame, drawn unlit in `color`.
struct ExportCurve {
  std::string name;
  const draw::LineSet* lines = nullptr;
  glm::dmat4 model{1.0};
  glm::vec3 color{1.0f};
  size_t segment_count() const { return lines->points.size() / 2; }
};

struct ExportView {
  int width = 800, height = 600;  // the view's picture in pixels
  glm::vec3 background{0.0f};
  ExportCamera camera;
  std::vector<scene::Light> lights;
  std::vector<scene::Material> materials;  // unique; ExportItem::Part::material
  std::vector<ExportItem> items;
  std::vector<ExportCurve> curves;
  glm::dvec3 bbox_min{0.0}, bbox_max{0.0};  // world box of the items' and curves' points
  int views_in_window = 1;                   // >1: only the first view was taken
  size_t triangle_count() const;
  size_t vertex_count() const;  // of all items, each item's vertices counted once
};

// The first view of frame.windows[0] in a picture of width x height pixels (0: the
// window statement's size, as a headless screenshot). false with *error when the
// frame has no window or the view shows neither a surface nor a curve.
bool pick_view(const scene::Frame& frame, int width, int height, ExportView* out, std::string* error);

// World position of vertex v of an item; its normal through the item's normal matrix.
glm::dvec3 world_position(const ExportItem& it, uint32_t v);
glm::dmat3 normal_matrix(const ExportItem& it);
glm::dvec3 world_normal(const glm::dmat3& normal_matrix, const glm::vec3& n);
// The unit normal of a triangle's world corners (0 for a degenerate one).
glm::dvec3 triangle_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Shortest text that reads back as the same float ("0.3", "1e-07"): the precision
// the renderer draws with, for the text formats.
std::string num(double v);
// Shortest text that reads back as the same double: for camera vectors, which POV-Ray
// checks for being perpendicular closer than float rounding keeps them.
std::string num_exact(double v);

}  // namespace slv::exporter
