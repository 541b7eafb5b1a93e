// Surfaces: FLAT, GOURAUD, PHONG and unlit. Positions and normals go to world space;
// GOURAUD lights each vertex twice (front normal and flipped) so that HOLLOW back
// faces are lit on their own side; the fragment stage picks by gl_FrontFacing. A
// textured GOURAUD surface is lit per fragment instead (its colour varies inside a
// triangle), so the vertex stage skips that work.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec2 a_texcoord;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse-transpose of the model's upper 3x3
uniform mat4 u_view_proj;
uniform int u_mode;            // 0 flat, 1 gouraud, 2 phong, 3 unlit
uniform int u_tex_mode;        // 0 none, 1 SLF_TEXMAP, 2 SLF_ENVMAP

out vec3 v_world;
out vec3 v_normal;
out vec3 v_front;
out vec3 v_back;
out vec4 v_color;
out vec2 v_texcoord;

void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_color = a_color;
  v_texcoord = a_texcoord;
  v_front = vec3(0.0);
  v_back = vec3(0.0);
  if (u_mode == 1 && u_tex_mode == 0) {
    float len = length(v_normal);
    vec3 n = len > 0.0 ? v_normal / len : vec3(0.0, 0.0, 1.0);
    v_front = slv_shade(v_world, n);
    v_back = slv_shade(v_world, -n);
  }
  gl_Position = u_view_proj * w;
}
