in vec2 g_offset;
uniform vec4 u_color;
out vec4 o_color;
void main() {
  if (dot(g_offset, g_offset) > 1.0) discard;  // disc, not square
  o_color = u_color;
}
