// The SLIDE light model (spec 11.5), shared by the vertex (GOURAUD) and fragment
// (FLAT, PHONG) stages: the program builder pastes this file after `#version`.
//
// ambient:      ka * light colour * material colour
// directional:  kd * max(n.l, 0) * colour * material  +  specular
// point / spot: the same, times min(1, (deaddistance / d)^falloff); spots further
//               times cos(off-axis angle)^angularfalloff, and zero outside `angle`.
// A texture (surface.frag.glsl) replaces the material colour by the texel: it is
// what ambient and diffuse light reflect, and what tints a metallic highlight.
// specular:     ks * max(n.h, 0)^exponent * mix(light colour, light colour * material
//               colour, metallic), only where n.l > 0: plastic highlights are the
//               light's colour, metallic ones are tinted by the surface.
//
// As fixed-function OpenGL (which SLIDE drew with) by default: an infinite viewer
// (the direction to the eye is the camera's axis everywhere, u_view_dir, not the
// direction to the eye point, so a flat face under a parallel camera has one colour)
// and Blinn's half vector h = normalize(l + v).
#define SLV_MAX_LIGHTS 8
#define SLV_AMBIENT 0
#define SLV_DIRECTIONAL 1
#define SLV_POINT 2
#define SLV_SPOT 3

uniform int u_num_lights;
uniform int u_light_type[SLV_MAX_LIGHTS];
uniform vec3 u_light_color[SLV_MAX_LIGHTS];
uniform vec3 u_light_pos[SLV_MAX_LIGHTS];     // world
uniform vec3 u_light_dir[SLV_MAX_LIGHTS];     // world, unit, the way the light shines
uniform vec4 u_light_param[SLV_MAX_LIGHTS];   // deaddistance, falloff, angularfalloff, cos(angle)
uniform vec3 u_eye;                           // world camera position
uniform vec3 u_view_dir;                      // world, unit: towards the viewer (camera +z)
uniform vec3 u_mat_color;
uniform vec4 u_mat_k;                         // ka, kd, ks, exponent
uniform float u_mat_metallic;

float slv_attenuation(int i, vec3 to_light, float dist) {
  float att = 1.0;
  float dead = u_light_param[i].x, falloff = u_light_param[i].y;
  if (falloff > 0.0 && dist > 0.0) att = min(1.0, pow(dead / dist, falloff));
  if (u_light_type[i] == SLV_SPOT) {
    float c = dot(-to_light, u_light_dir[i]);  // cos of the angle off the spot's axis
    if (c < u_light_param[i].w) return 0.0;    // outside the cone: dark
    att *= pow(max(c, 0.0), u_light_param[i].z);
  }
  return att;
}

// Lit colour at world point p with unit normal n (already facing the viewer's side),
// for a surface whose colour there is `base` (u_mat_color, or a texel).
vec3 slv_shade_base(vec3 p, vec3 n, vec3 base) {
  vec3 v = u_view_dir;
  vec3 sum = vec3(0.0);
  for (int i = 0; i < u_num_lights && i < SLV_MAX_LIGHTS; ++i) {
    vec3 lc = u_light_color[i];
    if (u_light_type[i] == SLV_AMBIENT) {
      sum += u_mat_k.x * lc * base;
      continue;
    }
    vec3 l;
    float att = 1.0;
    if (u_light_type[i] == SLV_DIRECTIONAL) {
      l = -u_light_dir[i];
    } else {
      vec3 d = u_light_pos[i] - p;
      float dist = length(d);
      l = dist > 0.0 ? d / dist : n;
      att = slv_attenuation(i, l, dist);
    }
    float ndl = dot(n, l);
    if (ndl <= 0.0 || att <= 0.0) continue;
    sum += att * u_mat_k.y * ndl * lc * base;
    vec3 h = normalize(l + v);
    float s = pow(max(dot(n, h), 0.0), max(u_mat_k.w, 1e-3));
    sum += att * u_mat_k.z * s * mix(lc, lc * base, u_mat_metallic);
  }
  return sum;
}

vec3 slv_shade(vec3 p, vec3 n) { return slv_shade_base(p, n, u_mat_color); }
