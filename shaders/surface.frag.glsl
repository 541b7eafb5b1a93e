in vec3 v_world;
in vec3 v_normal;
in vec3 v_front;
in vec3 v_back;
in vec4 v_color;

uniform int u_mode;  // 0 flat, 1 gouraud, 2 phong, 3 unlit

out vec4 o_color;

void main() {
  if (u_mode == 3) {
    o_color = v_color;
    return;
  }
  if (u_mode == 1) {
    o_color = vec4(gl_FrontFacing ? v_front : v_back, 1.0);
    return;
  }
  vec3 n;
  if (u_mode == 0) {
    // The facet's own plane from screen-space derivatives: in GL's window
    // coordinates (x right, y up) this cross product always points at the viewer,
    // which is the "flip on back faces" that HOLLOW asks for.
    n = normalize(cross(dFdx(v_world), dFdy(v_world)));
  } else {
    float len = length(v_normal);
    n = len > 0.0 ? v_normal / len : vec3(0.0, 0.0, 1.0);
    if (!gl_FrontFacing) n = -n;
  }
  o_color = vec4(slv_shade(v_world, n), 1.0);
}
