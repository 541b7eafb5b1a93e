in vec3 v_world;
in vec3 v_normal;
in vec3 v_front;
in vec3 v_back;
in vec4 v_color;
in vec2 v_texcoord;

uniform int u_mode;      // 0 flat, 1 gouraud, 2 phong, 3 unlit
uniform int u_tex_mode;  // 0 none, 1 SLF_TEXMAP, 2 SLF_ENVMAP
uniform sampler2D u_tex;
uniform mat3 u_view_rot; // world to eye rotation (the sphere map is in eye space)
uniform mat3 u_normal_matrix;        // as in the vertex stage
uniform samplerBuffer u_facet_normals;  // FLAT: one model-space normal per triangle
uniform int u_facet_mode;            // 1: read them; 0: the triangle's own plane
uniform int u_triangle_base;         // the draw call's first triangle (batches)

out vec4 o_color;

// SLF_ENVMAP as fixed-function OpenGL's GL_SPHERE_MAP: the reflected view direction
// in eye space picks the texel, so the image looks mirrored in the surface (its top
// seen above: v = 1 is the image's top row, as for maps).
vec2 slv_sphere_map(vec3 p, vec3 n) {
  vec3 r = u_view_rot * reflect(normalize(p - u_eye), n);
  float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
  return m > 0.0 ? r.xy / m + 0.5 : vec2(0.5);
}

void main() {
  if (u_mode == 3) {
    o_color = v_color;
    return;
  }
  if (u_mode == 1 && u_tex_mode == 0) {
    o_color = vec4(gl_FrontFacing ? v_front : v_back, 1.0);
    return;
  }
  vec3 n;
  if (u_mode == 0 && u_facet_mode == 1) {
    // The whole facet's normal (a non-planar quad is one colour), turned to the side
    // seen (HOLLOW back faces are lit on their own side).
    vec3 fn = texelFetch(u_facet_normals, gl_PrimitiveID + u_triangle_base).xyz;
    n = normalize(u_normal_matrix * fn);
    if (!gl_FrontFacing) n = -n;
  } else if (u_mode == 0) {
    // The triangle's own plane from screen-space derivatives: in GL's window
    // coordinates (x right, y up) this cross product always points at the viewer,
    // which is the "flip on back faces" that HOLLOW asks for.
    n = normalize(cross(dFdx(v_world), dFdy(v_world)));
  } else {
    float len = length(v_normal);
    n = len > 0.0 ? v_normal / len : vec3(0.0, 0.0, 1.0);
    if (!gl_FrontFacing) n = -n;
  }
  vec3 base = u_mat_color;
  if (u_tex_mode == 1) base = texture(u_tex, v_texcoord).rgb;
  else if (u_tex_mode == 2) base = texture(u_tex, slv_sphere_map(v_world, n)).rgb;
  o_color = vec4(slv_shade_base(v_world, n, base), 1.0);
}
