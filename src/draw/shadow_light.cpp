#include "og/draw/shadow_light.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

namespace {

bool Finite(const V3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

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

}  // namespace og
