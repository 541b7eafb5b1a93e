// Points as screen-space discs size_px across (gl_PointSize is not dependable
// everywhere and cannot be antialiased the same way in every context).
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport_px;
uniform float u_size_px;
uniform float u_depth_bias;

out vec2 g_offset;  // -1..1 across the square

void main() {
  vec4 p = gl_in[0].gl_Position;
  if (p.w <= 0.0 || p.z + p.w < 0.0) return;  // behind the near plane
  vec2 c = p.xy / p.w;
  float z = p.z / p.w - u_depth_bias;
  vec2 h = vec2(u_size_px) / u_viewport_px;  // half size in NDC = size_px/2 * 2/viewport
  g_offset = vec2(-1.0, -1.0); gl_Position = vec4(c + h * g_offset, z, 1.0); EmitVertex();
  g_offset = vec2( 1.0, -1.0); gl_Position = vec4(c + h * g_offset, z, 1.0); EmitVertex();
  g_offset = vec2(-1.0,  1.0); gl_Position = vec4(c + h * g_offset, z, 1.0); EmitVertex();
  g_offset = vec2( 1.0,  1.0); gl_Position = vec4(c + h * g_offset, z, 1.0); EmitVertex();
  EndPrimitive();
}
