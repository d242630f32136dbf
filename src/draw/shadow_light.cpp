#include "og/draw/shadow_light.h"

#include <cmath>
#include <cstdio>

#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/draw/frame.h"

namespace og {

namespace {

}  // namespace

ShadowLight ShadowLight::Parallel(const V3d& toward_light) {
  if (!Finite(toward_light) || !(toward_light.Length() > 0))
    throw Error("ShadowLight: the direction of a parallel light must be a finite non-zero vector");
  ShadowLight light;
  light.direction = toward_light.Normalized();
  return light;
}

ShadowLight ShadowLight::Central(const P3d& light_point) {
  if (!Finite(light_point.ToVector())) throw Error("ShadowLight: the point of a central light must be finite");
  ShadowLight light;
  light.central = true;
  light.position = light_point;
  return light;
}

V3d ShadowLight::TowardLight(const P3d& p) const {
  if (!central) return direction;
  const V3d d = position - p;
  const Real length = d.Length();
  return length > 0 ? d / length : direction;
}

std::optional<P3d> ShadowLight::OnPlane(const P3d& p, const V3d& n, Real d) const {
  const Real height = n * p.ToVector() - d;  // signed distance, times |n|
  if (!central) {
    const Real rise = n * direction;  // how fast the distance grows toward the light
    if (!(std::fabs(rise) > 1e-12 * n.Length())) return std::nullopt;
    const Real t = height / rise;     // p = shadow + t · direction
    if (t < -1e-9 * (1 + std::fabs(height))) return std::nullopt;  // p lies beyond the plane
    return p - t * direction;
  }
  // The ray from the light point L through p: L + s (p − L) meets the plane at s = hL / (hL − hp).
  const Real light_height = n * position.ToVector() - d;
  const Real denominator = light_height - height;
  if (!(std::fabs(denominator) > 1e-12 * (std::fabs(light_height) + std::fabs(height)))) return std::nullopt;
  const Real s = light_height / denominator;
  if (!(s >= 1 - 1e-9)) return std::nullopt;  // p beyond the plane, or the plane behind the light
  return position + s * (p - position);
}

Real SolidAngle(const V3d& a, const V3d& b, const V3d& c) {
  const Real la = a.Length(), lb = b.Length(), lc = c.Length();
  const Real numerator = a * (b ^ c);
  const Real denominator = la * lb * lc + (a * b) * lc + (a * c) * lb + (b * c) * la;
  return 2 * std::atan2(numerator, denominator);
}

void CheckLampOutside(const Frame& frame, std::span<const Mesh> closed, const std::string& who) {
  if (!frame.shadows || !frame.central_light) return;
  // The winding number of the closed surface about the lamp: ±1 inside, 0 outside.
  const P3d& lamp = frame.light_point;
  Real total = 0;
  for (const Mesh& mesh : closed) {
    const auto& v = mesh.vertices;
    const auto& i = mesh.indices;
    for (std::size_t k = 0; k + 2 < i.size(); k += 3) total += SolidAngle(v[i[k]] - lamp, v[i[k + 1]] - lamp, v[i[k + 2]] - lamp);
  }
  if (!(std::fabs(total) > 2 * PI)) return;
  char at[96];
  std::snprintf(at, sizeof at, "(%.6g, %.6g, %.6g)", lamp.x, lamp.y, lamp.z);
  throw Error(who + ": the lamp (PointLight at " + at +
              ") lies inside this closed surface, which casts shadows: its light cannot leave it, so a lamp must "
              "lie outside every opaque closed object while CastShadows is on");
}

}  // namespace og
