// Each segment becomes a quad width_px wide in window pixels, so thick lines look
// the same in every context (glLineWidth > 1 is not available in core profiles).
// Segments crossing the near plane are clipped first so that the division by w below
// never sees w <= 0.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport_px;  // viewport size in pixels
uniform float u_width_px;
uniform float u_depth_bias;  // NDC z pulled towards the viewer (lines over surfaces)

void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  const float eps = 1e-5;
  // Clip against the near plane (z > -w in clip space).
  float da = a.z + a.w, db = b.z + b.w;
  if (da < 0.0 && db < 0.0) return;
  if (da < 0.0) a = mix(a, b, (eps - da) / (db - da));
  else if (db < 0.0) b = mix(b, a, (eps - db) / (da - db));
  vec2 sa = a.xy / a.w * 0.5 * u_viewport_px;
  vec2 sb = b.xy / b.w * 0.5 * u_viewport_px;
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x) * (0.5 * u_width_px);
  // Extend half a width along the segment so that joints have no gaps.
  vec2 ext = dir * (0.5 * u_width_px);
  vec2 to_ndc = 2.0 / u_viewport_px;
  float za = a.z / a.w - u_depth_bias, zb = b.z / b.w - u_depth_bias;
  gl_Position = vec4((sa - ext + nrm) * to_ndc, za, 1.0); EmitVertex();
  gl_Position = vec4((sa - ext - nrm) * to_ndc, za, 1.0); EmitVertex();
  gl_Position = vec4((sb + ext + nrm) * to_ndc, zb, 1.0); EmitVertex();
  gl_Position = vec4((sb + ext - nrm) * to_ndc, zb, 1.0); EmitVertex();
  EndPrimitive();
}
