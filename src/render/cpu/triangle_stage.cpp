#include "triangle_stage.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace og::cpu {

namespace {

constexpr float kAmbient = 0.3f;

// x⁴⁰ by squaring (the shader's pow( x, 40.0 ), four times faster than std::pow).
double Pow40(double x) {
  const double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x32 = x8 * x8 * x8 * x8;
  return x32 * x8;
}

// The vertex shader: attributes 0–2 the world position (moved toward the eye), 3–5 the normal,
// 6–9 the colour.
ClipVertex Transform(const frontend::TriangleVertex& t, const frontend::Uniforms& u) {
  const V3d position = ToV3d(t.position);
  const V3d world = position + static_cast<Real>(t.offset) * u.TowardEye(position);
  const Vec4 c = u.world_to_clip.Apply(P3d(world.x, world.y, world.z));
  ClipVertex v;
  v.c[0] = c.x;
  v.c[1] = c.y;
  v.c[2] = LayerClipZ(c.z, c.w, t.layer);
  v.c[3] = c.w;
  v.clip_distance = u.clip_near ? c.z + c.w : 1.0;
  const double attributes[10] = {world.x, world.y, world.z, t.normal[0], t.normal[1], t.normal[2],
                                 Unorm(t.color[0]), Unorm(t.color[1]), Unorm(t.color[2]), Unorm(t.color[3])};
  for (int k = 0; k < 10; ++k) v.attr[k] = static_cast<float>(attributes[k]);
  return v;
}

// The fragment shader.
// The flat value of a triangle is its shading: 0 unlit, 1 diffuse, 2 diffuse + specular.
// In floats, as the shader computes.
struct Shade {
  float eye[3], toward_eye[3], light[3], light_point[3];
  bool ortho, central_light;
  std::shared_ptr<const ShadowMap> shadow;

  Shade(const frontend::Uniforms& u, std::shared_ptr<const ShadowMap> map)
      : eye{float(u.eye.x), float(u.eye.y), float(u.eye.z)},
        toward_eye{float(u.toward_eye.x), float(u.toward_eye.y), float(u.toward_eye.z)},
        light{float(u.light.x), float(u.light.y), float(u.light.z)},
        light_point{float(u.light_point.x), float(u.light_point.y), float(u.light_point.z)},
        ortho(u.ortho),
        central_light(u.central_light),
        shadow(std::move(map)) {}

  static float Dot(const float (&a)[3], const float (&b)[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  // The triangle's normal, either way round: the cross product of its sides in the world.
  static void Face(const TriangleWeights& w, float (&face)[3]) {
    float e1[3], e2[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = w.Corner(1, k) - w.Corner(0, k);
      e2[k] = w.Corner(2, k) - w.Corner(0, k);
    }
    face[0] = e1[1] * e2[2] - e1[2] * e2[1];
    face[1] = e1[2] * e2[0] - e1[0] * e2[2];
    face[2] = e1[0] * e2[1] - e1[1] * e2[0];
  }
  static void Normalize(float (&a)[3]) {
    const float scale = 1.0f / std::sqrt(Dot(a, a));
    for (float& c : a) c *= scale;
  }

  bool operator()(int, int, const TriangleWeights& w, const float (&b)[3], float (&rgba)[4], unsigned&,
                  std::uint32_t shading) const {
    for (int k = 0; k < 4; ++k) rgba[k] = w.Attr(b, 6 + k);
    if (shading >= 1) {
      float n[3] = {w.Attr(b, 3), w.Attr(b, 4), w.Attr(b, 5)};
      Normalize(n);
      // TowardEye( v_world )
      float view[3] = {toward_eye[0], toward_eye[1], toward_eye[2]};
      if (!ortho) {
        float d[3] = {eye[0] - w.Attr(b, 0), eye[1] - w.Attr(b, 1), eye[2] - w.Attr(b, 2)};
        if (Dot(d, d) > 0) {
          Normalize(d);
          std::copy(d, d + 3, view);
        }
      }
      // Surfaces are two-sided: light the side of the face that is seen (the shader's rule).
      float face[3];
      Face(w, face);
      if (Dot(face, view) < 0)
        for (float& c : face) c = -c;
      if (Dot(n, face) < 0)
        for (float& c : n) c = -c;
      const float p[3] = {w.Attr(b, 0), w.Attr(b, 1), w.Attr(b, 2)};
      float l[3] = {light[0], light[1], light[2]};
      if (central_light) {
        for (int k = 0; k < 3; ++k) l[k] = light_point[k] - p[k];
        Normalize(l);
      }
      const float lit = shadow ? shadow->LitFraction(p, n, l) : 1.0f;
      const float diffuse = kAmbient + (1.0f - kAmbient) * std::max(Dot(n, l), 0.0f) * lit;
      for (int k = 0; k < 3; ++k) rgba[k] *= diffuse;
      if (shading >= 2) {
        float h[3] = {l[0] + view[0], l[1] + view[1], l[2] + view[2]};
        Normalize(h);
        const auto specular = static_cast<float>(0.45 * Pow40(std::max(Dot(n, h), 0.0f)) * lit);
        for (int k = 0; k < 3; ++k) rgba[k] += specular;
      }
    }
    for (int k = 0; k < 3; ++k) rgba[k] = std::min(rgba[k], 1.0f);
    return true;
  }
};

}  // namespace

std::unique_ptr<DrawCommand> TriangleStage::Prepare(const std::vector<frontend::TriangleVertex>& vertices, std::size_t first,
                                                    std::size_t count, const frontend::Uniforms& u, const BandLayout& layout,
                                                    const MergeState& state, std::shared_ptr<const ShadowMap> shadow) {
  auto geometry = std::make_shared<Geometry>(layout, 10);
  geometry->Reserve(count / 3);
  for (std::size_t i = first; i + 2 < first + count && i + 2 < vertices.size(); i += 3) {
    const ClipPolygon polygon = Clip(Transform(vertices[i], u), Transform(vertices[i + 1], u),
                                     Transform(vertices[i + 2], u), u.clip_near);
    const float shading = vertices[i + 2].shading;  // flat: GL takes the last corner's
    geometry->Add(polygon, shading > 1.5f ? 2u : shading > 0.5f ? 1u : 0u);
  }
  return MakeCommand(std::move(geometry), Shade(u, std::move(shadow)), state);
}

}  // namespace og::cpu
