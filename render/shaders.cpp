#include "render/shaders.h"

namespace packsim::render::shaders {

namespace {

const char* kVersion = "#version 330 core\n";

// Deferred shading: the geometry pass stores albedo, specular strength, normal and depth;
// the lighting pass shades each visible pixel once. Impostors write gl_FragDepth, which
// disables early depth rejection, so every overlapping fragment runs: keeping that pass cheap
// and shading (shadow look-ups above all) once per pixel is what keeps 15 000 spheres fast.
const char* kTargets = R"(
layout(location = 0) out vec4 o_albedo;  // rgb albedo, a specular strength
layout(location = 1) out vec4 o_normal;  // xyz eye-space normal, w shininess / 128
void write_targets(vec3 n, vec3 albedo, float shininess, float specular) {
  o_albedo = vec4(albedo, specular);
  o_normal = vec4(n, shininess / 128.0);
}
)";

}  // namespace

std::string sphere_vertex() {
  return std::string(kVersion) + R"(
// One instance per sphere: a quad facing the camera that covers the sphere's silhouette; the
// fragment shader ray-casts the exact sphere (an impostor), so a sphere costs two triangles.
layout(location = 0) in vec3 a_centre;
layout(location = 1) in float a_radius;
layout(location = 2) in vec3 a_color;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform bool u_ortho;
out vec3 v_pos;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_color;
const vec2 kCorner[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
void main() {
  vec3 c = (u_view * vec4(a_centre, 1.0)).xyz;
  vec2 k = kCorner[gl_VertexID];
  // 2 % wider than the silhouette so its edge pixels are never missed.
  const float kCover = 1.02;
  vec3 p;
  if (u_ortho) {
    p = c + vec3(k * a_radius * kCover, a_radius);
  } else {
    // Through the centre, across the line of sight; the tangent cone meets that plane in a
    // circle of radius r d / sqrt(d^2 - r^2).
    float d = length(c);
    vec3 w = c / d;
    vec3 u = normalize(cross(w, abs(w.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 v = cross(u, w);
    float s = a_radius * d / sqrt(max(d * d - a_radius * a_radius, 1e-12 * d * d)) * kCover;
    p = c + (k.x * u + k.y * v) * s;
  }
  v_pos = p;
  v_centre = c;
  v_radius = a_radius;
  v_color = a_color;
  gl_Position = u_proj * vec4(p, 1.0);
}
)";
}

std::string sphere_fragment(bool shadow_pass) {
  std::string s = std::string(kVersion) + (shadow_pass ? "#define SHADOW_PASS 1\n" : "");
  if (!shadow_pass) s += kTargets;
  s += R"(
in vec3 v_pos;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_color;
uniform mat4 u_proj;
uniform bool u_ortho;
void main() {
  vec3 offset;  // from the centre to the visible surface point
  float r2 = v_radius * v_radius;
  if (u_ortho) {
    // Parallel rays along -z: the surface point is exact, no cancellation.
    vec2 delta = v_pos.xy - v_centre.xy;
    float q = dot(delta, delta);
    if (q > r2) discard;
    offset = vec3(delta, sqrt(r2 - q));
  } else {
    vec3 ray = normalize(v_pos);
    float along = dot(v_centre, ray);
    vec3 miss = ray * along - v_centre;
    float d2 = dot(miss, miss);
    if (d2 > r2) discard;
    offset = ray * (along - sqrt(r2 - d2)) - v_centre;
  }
  vec3 p = v_centre + offset;
  vec4 clip = u_proj * vec4(p, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
#ifndef SHADOW_PASS
  write_targets(offset / v_radius, v_color, 40.0, 1.0);
#endif
}
)";
  return s;
}

std::string die_vertex() {
  return std::string(kVersion) + R"(
layout(location = 0) in vec3 a_position;  // die model, edge 1
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_pip;
layout(location = 3) in vec3 a_centre;    // per instance
layout(location = 4) in vec4 a_rotation;  // quaternion body -> world (x, y, z, w)
layout(location = 5) in vec3 a_size;      // edges along the body axes
layout(location = 6) in vec3 a_color;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec3 v_pos;
out vec3 v_normal;
out float v_pip;
flat out vec3 v_color;
vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
void main() {
  vec3 world = a_centre + rotate(a_rotation, a_position * a_size);
  // Normals of a box scaled unevenly: divide by the scale, then rotate.
  vec3 n = rotate(a_rotation, normalize(a_normal / a_size));
  vec4 eye = u_view * vec4(world, 1.0);
  v_pos = eye.xyz;
  v_normal = mat3(u_view) * n;
  v_pip = a_pip;
  v_color = a_color;
  gl_Position = u_proj * eye;
}
)";
}

std::string die_fragment(bool shadow_pass) {
  if (shadow_pass) return std::string(kVersion) + "void main() {}\n";
  return std::string(kVersion) + kTargets + R"(
in vec3 v_pos;
in vec3 v_normal;
in float v_pip;
flat in vec3 v_color;
const vec3 kPipColor = vec3(0.08, 0.08, 0.10);
void main() {
  vec3 n = normalize(v_normal);
  vec3 albedo = mix(v_color, kPipColor, step(0.5, v_pip));
  write_targets(n, albedo, 24.0, 0.6);
}
)";
}

std::string fullscreen_vertex() {
  return std::string(kVersion) + R"(
// One triangle that covers the viewport.
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";
}

std::string ssao_fragment() {
  return std::string(kVersion) + R"(
// Screen-space ambient occlusion (Crytek's idea with a normal-oriented hemisphere, as in
// Chapman's and LearnOpenGL's write-ups): of 16 fixed points in the hemisphere above the
// surface, the fraction hidden behind other surfaces darkens the ambient light. The kernel
// and the 4x4 rotation pattern are fixed, so the result is deterministic; the blur pass
// removes the pattern.
uniform sampler2D u_depth;
uniform sampler2D u_normal;
uniform mat4 u_proj;
uniform mat4 u_inv_proj;
uniform vec2 u_size;          // full-resolution image, pixels
uniform int u_step;           // full-resolution pixels per occlusion pixel (the supersampling)
uniform vec3 u_kernel[16];    // unit hemisphere (z up), denser near the centre
uniform vec3 u_rotation[16];  // 4x4 tile of tangent-plane directions
uniform float u_radius;       // eye units
out float o_ao;
vec3 eye_at(vec2 uv, float depth) {
  vec4 e = u_inv_proj * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  return e.xyz / e.w;
}
void main() {
  // Occlusion varies slowly: it is computed once per output pixel, from the middle
  // full-resolution sample, and filtered up in the lighting pass.
  ivec2 low = ivec2(gl_FragCoord.xy);
  ivec2 px = low * u_step + u_step / 2;
  float depth = texelFetch(u_depth, px, 0).r;
  if (depth >= 1.0) { o_ao = 1.0; return; }
  vec3 p = eye_at((vec2(px) + 0.5) / u_size, depth);
  vec3 n = normalize(texelFetch(u_normal, px, 0).xyz);
  vec3 r = u_rotation[(low.x & 3) + 4 * (low.y & 3)];
  vec3 t = r - n * dot(r, n);
  if (dot(t, t) < 1e-6) t = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  t = normalize(t - n * dot(t, n));
  mat3 tbn = mat3(t, cross(n, t), n);
  float hidden = 0.0;
  for (int i = 0; i < 16; ++i) {
    vec3 s = p + tbn * u_kernel[i] * u_radius;
    vec4 c = u_proj * vec4(s, 1.0);
    vec2 uv = c.xy / c.w * 0.5 + 0.5;
    float d = texture(u_depth, uv).r;
    if (d >= 1.0) continue;
    float surface_z = eye_at(uv, d).z;
    // Only occluders within the radius count, fading out beyond it (no dark halos around
    // near objects seen against far ones).
    float near = smoothstep(0.0, 1.0, u_radius / max(abs(p.z - surface_z), 1e-9));
    hidden += (surface_z >= s.z + 0.02 * u_radius ? 1.0 : 0.0) * near;
  }
  o_ao = 1.0 - hidden / 16.0;
}
)";
}

std::string blur_fragment() {
  return std::string(kVersion) + R"(
// 4x4 box blur: exactly one tile of the rotation pattern, so the pattern averages out.
uniform sampler2D u_ao;
out float o_ao;
void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_ao, 0);
  float sum = 0.0;
  for (int i = -2; i < 2; ++i)
    for (int j = -2; j < 2; ++j) sum += texelFetch(u_ao, clamp(px + ivec2(i, j), ivec2(0), size - 1), 0).r;
  o_ao = sum / 16.0;
}
)";
}

std::string lighting_fragment() {
  return std::string(kVersion) + R"(
// Key light with a shadow map, fill light, Blinn-Phong highlight, ambient light darkened by
// the occlusion. Weights: ambient and key sum to ~1 on a lit face, so colours keep their
// value where nothing shadows them.
uniform sampler2D u_depth;
uniform sampler2D u_albedo;
uniform sampler2D u_normal;
uniform sampler2D u_ao;        // low resolution, linear filtering
uniform bool u_use_ao;
uniform vec3 u_background;
uniform mat4 u_inv_proj;
uniform vec2 u_size;
uniform bool u_ortho;
uniform vec3 u_key_dir;        // towards the key light, unit
uniform vec3 u_fill_dir;       // towards the fill light, unit
uniform bool u_shadows;
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_eye_to_shadow;  // eye -> shadow map [0,1]^3
uniform float u_shadow_texel;  // one texel of the map, in map coordinates
uniform float u_normal_offset; // eye units: look the shadow up this far along the normal (against acne)
uniform float u_shadow_bias;   // map depth units, subtracted from the compared depth
const float kAmbient = 0.40, kKey = 0.62, kFill = 0.12, kSpecular = 0.28;
out vec4 o_color;

float shadow_factor(vec3 p, vec3 n) {
  if (!u_shadows) return 1.0;
  vec4 s = u_eye_to_shadow * vec4(p + n * u_normal_offset, 1.0);
  vec3 q = s.xyz / s.w;
  // Four bilinear percentage-closer look-ups half a texel apart: a 3x3-texel soft edge.
  float lit = 0.0;
  for (int i = 0; i < 4; ++i) {
    vec2 o = (vec2(i & 1, i >> 1) - 0.5) * u_shadow_texel;
    lit += texture(u_shadow_map, vec3(q.xy + o, q.z - u_shadow_bias));
  }
  return 0.25 * lit;
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(u_depth, px, 0).r;
  if (depth >= 1.0) { o_color = vec4(u_background, 1.0); return; }
  vec2 uv = (vec2(px) + 0.5) / u_size;
  vec4 e = u_inv_proj * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  vec3 p = e.xyz / e.w;
  vec4 material = texelFetch(u_albedo, px, 0);
  vec4 nw = texelFetch(u_normal, px, 0);
  vec3 n = normalize(nw.xyz);
  vec3 albedo = material.rgb;
  vec3 to_eye = u_ortho ? vec3(0.0, 0.0, 1.0) : normalize(-p);
  float ndl = max(dot(n, u_key_dir), 0.0);
  float lit = ndl > 0.0 ? shadow_factor(p, n) : 0.0;
  vec3 h = normalize(u_key_dir + to_eye);
  float spec = ndl > 0.0 ? pow(max(dot(n, h), 0.0), nw.w * 128.0) : 0.0;
  float fill = max(dot(n, u_fill_dir), 0.0);
  float ao = u_use_ao ? texture(u_ao, uv).r : 1.0;
  vec3 c = albedo * (kAmbient * ao + kKey * ndl * lit + kFill * fill) + vec3(material.a * kSpecular * spec * lit);
  o_color = vec4(min(c, vec3(1.0)), 1.0);
}
)";
}

std::string wall_vertex() {
  return std::string(kVersion) + R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform bool u_ortho;
uniform float u_lift;  // eye units towards the camera, so particles resting on a wall stay behind the glass
out vec3 v_normal;
void main() {
  v_normal = mat3(u_view) * a_normal;
  vec4 eye = u_view * vec4(a_position, 1.0);
  eye.xyz += (u_ortho ? vec3(0.0, 0.0, 1.0) : -normalize(eye.xyz)) * u_lift;
  gl_Position = u_proj * eye;
}
)";
}

std::string wall_fragment() {
  return std::string(kVersion) + R"(
// Glass-like walls: a tint that is stronger where the wall is seen edge-on or faces the light.
in vec3 v_normal;
uniform vec3 u_color;
uniform float u_opacity;
uniform vec3 u_key_dir;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  float shade = 0.80 + 0.20 * abs(dot(n, u_key_dir));
  float grazing = 1.0 - abs(n.z);
  o_color = vec4(u_color * shade, clamp(u_opacity * (1.0 + 0.8 * grazing), 0.0, 1.0));
}
)";
}

std::string edge_vertex() {
  return std::string(kVersion) + R"(
// One instance per edge: a screen-aligned quad of constant width in pixels, capped by half a
// width at each end so corners close.
layout(location = 0) in vec3 a_from;
layout(location = 1) in vec3 a_to;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec2 u_size;        // viewport, pixels
uniform float u_width_px;
uniform bool u_ortho;
uniform float u_lift;       // eye units towards the camera, as for the walls
vec4 lifted(vec3 p) {
  vec4 eye = u_view * vec4(p, 1.0);
  eye.xyz += (u_ortho ? vec3(0.0, 0.0, 1.0) : -normalize(eye.xyz)) * u_lift;
  return u_proj * eye;
}
void main() {
  int corner = gl_VertexID;  // 0..5 -> (end, side)
  int end = (corner == 1 || corner == 2 || corner == 4) ? 1 : 0;
  float side = (corner == 2 || corner == 4 || corner == 5) ? 1.0 : -1.0;
  vec4 c0 = lifted(a_from);
  vec4 c1 = lifted(a_to);
  vec2 s0 = c0.xy / c0.w * u_size * 0.5, s1 = c1.xy / c1.w * u_size * 0.5;
  vec2 dir = s1 - s0;
  dir = length(dir) > 1e-6 ? normalize(dir) : vec2(1.0, 0.0);
  vec2 across = vec2(-dir.y, dir.x);
  vec4 c = end == 1 ? c1 : c0;
  vec2 shift = (across * side + dir * (end == 1 ? 1.0 : -1.0)) * 0.5 * u_width_px;
  c.xy += shift * 2.0 / u_size * c.w;
  gl_Position = c;
}
)";
}

std::string edge_fragment() {
  return std::string(kVersion) + R"(
uniform vec3 u_color;
out vec4 o_color;
void main() { o_color = vec4(u_color, 1.0); }
)";
}

}  // namespace packsim::render::shaders
