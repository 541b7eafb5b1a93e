// Small meshes and cameras for the renderer's golden tests, built directly as
// scene::MeshBuffers / scene::View (no parser, no scene layer).
#pragma once

#include "scene/draw_list.h"

namespace slv::golden {

// Unit cube [-0.5, 0.5]^3: 24 vertices (4 per face, face normals), 12 triangles
// wound counter-clockwise seen from outside, 12 polygon edges.
scene::MeshBuffers make_cube(uint64_t id);
// UV sphere of radius r with smooth normals (stacks x slices), edges along both.
scene::MeshBuffers make_sphere(uint64_t id, float r, int stacks, int slices);
// A square in the z = 0 plane, side `size`, normal +z (front face towards +z).
scene::MeshBuffers make_quad(uint64_t id, float size);

// A perspective camera at `eye` looking at `target` (up +y), frustum half-width
// `half` at distance 1.
scene::View look_at_view(const glm::vec3& eye, const glm::vec3& target, float half, bool perspective);

scene::Light ambient(float level);
scene::Light directional(const glm::vec3& dir, const glm::vec3& color = glm::vec3(1.0f));
scene::Light point_light(const glm::vec3& pos, float deaddistance, float falloff);
scene::Light spot_light(const glm::vec3& pos, const glm::vec3& dir, float angle_deg,
                        float angularfalloff);

}  // namespace slv::golden
