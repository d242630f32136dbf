// GLSL 3.30 sources of the four pipelines (segments, triangles, glyphs, images), as C++ raw strings.
#pragma once

namespace og::gl::shaders {

// Every stage starts with the version, then its #define/#extension lines, then kCommon.
inline constexpr const char* kVersion = "#version 330 core\n";

// The frame's transform and the move of lines toward the eye.
inline constexpr const char* kCommon = R"(
uniform mat4 u_world_to_clip;
uniform vec2 u_viewport;      // pixels
uniform vec3 u_eye;           // perspective camera position
uniform vec3 u_toward_eye;    // orthographic (and 2D) direction toward the viewer
uniform bool u_ortho;
uniform bool u_clip_near;     // 3D: cut away what lies in front of the near plane

vec3 TowardEye(vec3 p) {
  if (u_ortho) return u_toward_eye;
  vec3 d = u_eye - p;
  return dot(d, d) > 0.0 ? normalize(d) : u_toward_eye;
}

// A layer in [-1, 1] is the item's place in the frame; a layer above 1.5 means true depth,
// squeezed into [0, 1] so that items drawn on top can use [-1, 0).
float LayerDepth(float ndc_z, float layer) { return layer > 1.5 ? 0.5 * (ndc_z + 1.0) : layer; }
)";

inline constexpr const char* kSegmentVertex = R"(
layout(location = 0) in vec3 a_p0;
layout(location = 1) in vec3 a_p1;
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_half_width;
layout(location = 4) in float a_layer;
layout(location = 5) in float a_offset;
layout(location = 6) in vec2 a_cut0;
layout(location = 7) in vec2 a_cut1;
flat out vec2 v_a;
flat out vec2 v_b;
flat out float v_half_width;
flat out vec4 v_color;
flat out vec4 v_cuts;     // the normals of the cuts through v_a and v_b; (0, 0) for a round cap

// Moves a clip-space end point that lies in front of the near plane onto it, along the segment.
vec4 ClipToNear(vec4 p, vec4 other) {
  float dp = p.z + p.w, dother = other.z + other.w;
  return (u_clip_near && dp < 0.0 && dother > 0.0) ? mix(p, other, dp / (dp - dother)) : p;
}

void main() {
  vec4 c0 = u_world_to_clip * vec4(a_p0 + a_offset * TowardEye(a_p0), 1.0);
  vec4 c1 = u_world_to_clip * vec4(a_p1 + a_offset * TowardEye(a_p1), 1.0);
  v_color = a_color;
  v_half_width = a_half_width;
  if (u_clip_near && c0.z + c0.w < 0.0 && c1.z + c1.w < 0.0) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // wholly behind: a degenerate quad outside the view
    return;
  }
  vec4 n0 = ClipToNear(c0, c1), n1 = ClipToNear(c1, c0);
  // An end moved onto the near plane is no longer at its joint.
  v_cuts = vec4(u_clip_near && c0.z + c0.w < 0.0 ? vec2(0.0) : a_cut0, u_clip_near && c1.z + c1.w < 0.0 ? vec2(0.0) : a_cut1);
  vec3 d0 = n0.xyz / n0.w, d1 = n1.xyz / n1.w;
  v_a = (d0.xy * 0.5 + 0.5) * u_viewport;
  v_b = (d1.xy * 0.5 + 0.5) * u_viewport;

  // The quad covers the capsule plus one pixel for the antialiased rim.
  vec2 dir = v_b - v_a;
  float len = length(dir);
  dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
  vec2 across = vec2(-dir.y, dir.x);
  float r = max(a_half_width, 0.5) + 1.0;
  bool at_end = gl_VertexID >= 2;
  float side = (gl_VertexID & 1) == 0 ? -1.0 : 1.0;
  vec2 s = (at_end ? v_b + dir * r : v_a - dir * r) + across * side * r;
  float z = at_end ? LayerDepth(d1.z, a_layer) : LayerDepth(d0.z, a_layer);
  gl_Position = vec4(s / u_viewport * 2.0 - 1.0, z, 1.0);
}
)";

// Needs OG_TRANSLUCENT and OG_SAMPLE_MASK defined (0 or 1), and with OG_SAMPLE_MASK the
// GL_ARB_sample_shading extension enabled, in front of it.
inline constexpr const char* kSegmentFragment = R"(
flat in vec2 v_a;
flat in vec2 v_b;
flat in float v_half_width;
flat in vec4 v_color;
flat in vec4 v_cuts;
uniform int u_samples;
// Opaque lines in 3D are drawn in three passes: 1 the cores (the pixels covered wholly), writing
// depth; 3 the depths of the rim pixels covered by half or more; 2 the rims, blended without
// writing depth, so that the faint rim of one segment never hides the core of a farther
// neighbour at a join. 0 (2D): everything in one pass.
uniform int u_coverage_pass;
// Opaque lines in 3D over depth-tested translucent surfaces: 1 only what lies behind the nearest
// of them (or where none is), drawn before them; 2 only what lies in front, drawn after them at
// full strength; 0 everything.
uniform int u_translucent_split;
uniform sampler2D u_translucent_depth;  // TranslucentDepth: the nearest one's, 1 where none is
out vec4 o_color;

// On which side of the cut through o with the normal n a pixel centre lies.
float Side(vec2 p, vec2 o, vec2 n) { return (p.x - o.x) * n.x + (p.y - o.y) * n.y; }

void main() {
  vec2 p = gl_FragCoord.xy, ab = v_b - v_a;
  // The same expressions at both sides of a joint, so that its two segments split it exactly.
  if (v_cuts.xy != vec2(0.0) && Side(p, v_a, v_cuts.xy) < 0.0) discard;
  if (v_cuts.zw != vec2(0.0) && Side(p, v_b, v_cuts.zw) >= 0.0) discard;
  float t = clamp(dot(p - v_a, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
  float d = length(p - (v_a + t * ab));
  // Lines thinner than a pixel are drawn one pixel wide and correspondingly fainter.
  float coverage = clamp(max(v_half_width, 0.5) + 0.5 - d, 0.0, 1.0) * min(1.0, 2.0 * v_half_width);
  if (coverage <= 0.0) discard;
#if !OG_TRANSLUCENT
  if (u_translucent_split != 0) {
    float nearest = texelFetch(u_translucent_depth, ivec2(gl_FragCoord.xy), 0).r;
    bool in_front = nearest < 1.0 && gl_FragCoord.z <= nearest;
    if (in_front != (u_translucent_split == 2)) discard;
  }
  if ((u_coverage_pass == 1 && coverage < 1.0) || (u_coverage_pass >= 2 && coverage >= 1.0)) discard;
  if (u_coverage_pass == 3 && coverage < 0.5) discard;
#endif
#if OG_TRANSLUCENT && OG_SAMPLE_MASK
  if (u_samples > 1) {
    // Coverage as samples, colour alpha for blending: overlapping parts of one item (the joins)
    // then blend once per sample, because the item's depth is written and tested with GL_LESS.
    int k = int(coverage * float(u_samples) + 0.5);
    if (k == 0) discard;
    gl_SampleMask[0] = (1 << k) - 1;
    o_color = v_color;
    return;
  }
#endif
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

inline constexpr const char* kTriangleVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_layer;
layout(location = 4) in float a_offset;
layout(location = 5) in float a_shading;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;
flat out float v_shading;

void main() {
  v_world = a_position + a_offset * TowardEye(a_position);
  v_normal = a_normal;
  v_color = a_color;
  v_shading = a_shading;
  vec4 c = u_world_to_clip * vec4(v_world, 1.0);
  gl_ClipDistance[0] = u_clip_near ? c.z + c.w : 1.0;
  c.z = LayerDepth(c.z / c.w, a_layer) * c.w;
  gl_Position = c;
}
)";

inline constexpr const char* kTriangleFragment = R"(
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
flat in float v_shading;
uniform vec3 u_light;  // unit vector toward the parallel light
uniform vec3 u_light_point;
out vec4 o_color;

const float kAmbient = 0.3;

void main() {
  vec4 color = v_color;
  if (v_shading > 0.5) {
    vec3 n = normalize(v_normal);
    vec3 v = TowardEye(v_world);
    // Surfaces are two-sided: light the side that is seen. That is the side of the face (its
    // normal from the position's derivatives, turned to the eye), not of the interpolated normal:
    // near a fold (a wave's crest) or an outline that may lean away from the eye on the side
    // seen, and turned round it lit the surface from behind (dark specks along the crests).
    vec3 face = cross(dFdx(v_world), dFdy(v_world));
    if (dot(face, v) < 0.0) face = -face;
    if (dot(n, face) < 0.0) n = -n;
    vec3 l = u_central_light ? normalize(u_light_point - v_world) : u_light;
    float diffuse = max(dot(n, l), 0.0);
#if OG_SHADOWS
    // A fragment turned away from the light has no diffuse light to shadow: without a highlight
    // its colour does not depend on the map, and llvmpipe skips the nine look-ups.
    float lit = u_shadows && (diffuse > 0.0 || v_shading > 1.5) ? LitFraction(v_world, n, l) : 1.0;
#else
    // Frames without shadows draw with this variant: the look-ups, even never taken, cost
    // llvmpipe a third of stormy_ocean's frame.
    const float lit = 1.0;
#endif
    color.rgb *= kAmbient + (1.0 - kAmbient) * diffuse * lit;
    if (v_shading > 1.5) {
      // pow( x, 40.0 ) by squaring, as cpu::TriangleStage computes it, cheaper than exp2 and log2
      float x = max(dot(n, normalize(l + v)), 0.0), x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
      color.rgb += vec3(0.45 * (x8 * x8 * x8 * x8) * x8 * lit);
    }
  }
  o_color = vec4(min(color.rgb, vec3(1.0)), color.a);
}
)";

// The depth-only pass of the translucent surfaces (TranslucentDepth): the triangle vertex shader's
// depth, no colour.
inline constexpr const char* kDepthOnlyFragment = R"(
void main() {}
)";

// The shadow test of lit fragments (cpu::ShadowMap::LitFraction is the same in C++): the
// fragment's linear depth from the light, less a bias of one texel and two per unit of slope,
// against the (2·1 + 1)² nearest texels of the map; the fraction that passes is how lit it is.
inline constexpr const char* kShadowLookup = R"(
uniform bool u_central_light;
uniform bool u_shadows;
uniform sampler2D u_shadow_map;
uniform mat4 u_world_to_light;
uniform vec3 u_light_origin;
uniform vec3 u_light_forward;
uniform vec2 u_light_depth;  // scale, offset
uniform float u_light_texel;
uniform int u_shadow_size;

float LitFraction(vec3 p, vec3 n, vec3 l) {
  vec4 c = u_world_to_light * vec4(p, 1.0);
  if (c.w <= 0.0) return 1.0;
  vec2 t = (c.xy / c.w * 0.5 + 0.5) * float(u_shadow_size);
  float along = dot(u_light_forward, p - u_light_origin);
  float depth = along * u_light_depth.x + u_light_depth.y;
  float texel = u_light_texel * (u_central_light ? along : 1.0);
  float cosine = clamp(abs(dot(n, l)), 0.05, 1.0);
  float slope = min(sqrt(1.0 - cosine * cosine) / cosine, 8.0);
  float reference = depth - texel * (1.0 + 2.0 * slope) * u_light_depth.x;
  ivec2 centre = ivec2(floor(t));
  float lit = 0.0;
  if (all(greaterThanEqual(centre, ivec2(1))) && all(lessThan(centre, ivec2(u_shadow_size - 1)))) {
    // The whole 3 × 3 block inside the map, as for nearly every fragment: no test a texel.
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i) lit += step(reference, texelFetch(u_shadow_map, centre + ivec2(i, j), 0).r);
    return lit / 9.0;
  }
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      ivec2 q = centre + ivec2(i, j);
      if (q.x < 0 || q.y < 0 || q.x >= u_shadow_size || q.y >= u_shadow_size) lit += 1.0;
      else if (reference <= texelFetch(u_shadow_map, q, 0).r) lit += 1.0;
    }
  return lit / 9.0;
}
)";

// The depth pass from the light: the linear depth of every casting triangle into an R32F map.
inline constexpr const char* kShadowVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 3) in float a_layer;
layout(location = 5) in float a_shading;
uniform mat4 u_world_to_light;
uniform vec3 u_light_origin;
uniform vec3 u_light_forward;
uniform vec2 u_light_depth;
out float v_depth;

void main() {
  v_depth = dot(u_light_forward, a_position - u_light_origin) * u_light_depth.x + u_light_depth.y;
  bool casts = a_shading > 0.5 && a_layer > 1.5;  // frontend::ShadowView::Casts
  gl_Position = casts ? u_world_to_light * vec4(a_position, 1.0) : vec4(2.0, 2.0, 2.0, 1.0);
}
)";

inline constexpr const char* kShadowFragment = R"(
in float v_depth;
out vec4 o_depth;

void main() { o_depth = vec4(v_depth, 0.0, 0.0, 1.0); }
)";

inline constexpr const char* kGlyphVertex = R"(
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in float a_depth;
layout(location = 2) in vec2 a_texel;
layout(location = 3) in vec4 a_color;
out vec2 v_texel;
out vec4 v_color;

void main() {
  v_texel = a_texel;
  v_color = a_color;
  gl_Position = vec4(a_pixel.x / u_viewport.x * 2.0 - 1.0, 1.0 - a_pixel.y / u_viewport.y * 2.0, a_depth, 1.0);
}
)";

inline constexpr const char* kGlyphFragment = R"(
in vec2 v_texel;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 o_color;

void main() {
  float coverage = texture(u_atlas, v_texel / vec2(textureSize(u_atlas, 0))).r;
  if (coverage <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

// A pixel image: a quad in z = 0 whose texture holds premultiplied RGBA.
inline constexpr const char* kImageVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_texel;  // [0, 1]², (0, 0) at the top left pixel's corner
layout(location = 2) in float a_layer;
layout(location = 3) in float a_offset;
layout(location = 4) in float a_opacity;
out vec2 v_texel;
flat out float v_opacity;

void main() {
  v_texel = a_texel;
  v_opacity = a_opacity;
  vec4 c = u_world_to_clip * vec4(a_position + a_offset * TowardEye(a_position), 1.0);
  gl_ClipDistance[0] = u_clip_near ? c.z + c.w : 1.0;
  c.z = LayerDepth(c.z / c.w, a_layer) * c.w;
  gl_Position = c;
}
)";

inline constexpr const char* kImageFragment = R"(
in vec2 v_texel;
flat in float v_opacity;
uniform sampler2D u_image;
out vec4 o_color;

void main() {
  vec4 color = texture(u_image, v_texel) * v_opacity;  // premultiplied
  if (color.a <= 0.0) discard;  // transparent pixels leave the depth alone, too
  o_color = color;
}
)";

}  // namespace og::gl::shaders
