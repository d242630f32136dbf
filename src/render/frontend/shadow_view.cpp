#include "shadow_view.h"

#include <algorithm>
#include <cmath>

namespace og::frontend {

namespace {

// Right and up vectors completing `forward` to an orthonormal frame.
void Complete(const V3d& forward, V3d& right, V3d& up) {
  const V3d helper = std::fabs(forward.z) < 0.9 ? V3d(0, 0, 1) : V3d(1, 0, 0);
  right = (forward ^ helper).Normalized();
  up = right ^ forward;
}

void SetRow(Mat4& m, int row, const V3d& v, Real w) {
  m.m[row][0] = v.x;
  m.m[row][1] = v.y;
  m.m[row][2] = v.z;
  m.m[row][3] = w;
}

// The bounding sphere (of the bounding box) of the casting triangles; false without any.
bool CasterBounds(const std::vector<TriangleVertex>& triangles, V3d& center, Real& radius) {
  V3d lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
  bool any = false;
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
    if (!ShadowView::Casts(triangles[i + 2])) continue;
    for (std::size_t k = i; k < i + 3; ++k) {
      const float* p = triangles[k].position;
      lo = V3d(std::min<Real>(lo.x, p[0]), std::min<Real>(lo.y, p[1]), std::min<Real>(lo.z, p[2]));
      hi = V3d(std::max<Real>(hi.x, p[0]), std::max<Real>(hi.y, p[1]), std::max<Real>(hi.z, p[2]));
    }
    any = true;
  }
  if (!any) return false;
  center = 0.5 * (lo + hi);
  radius = std::max(0.5 * (hi - lo).Length(), 1e-6);
  return std::isfinite(radius);
}

}  // namespace

ShadowView ShadowView::For(const Frame& frame, const FrameBatches& batches) {
  ShadowView s;
  V3d center;
  Real radius = 0;
  if (!frame.shadows || frame.view.Is2d() || !CasterBounds(batches.opaque_triangles, center, radius)) return s;
  const ShadowLight light = frame.Light();
  s.on = true;
  s.size = kSize;
  s.central = light.central;
  V3d right, up;
  if (!light.central) {
    // Along the rays, over the scene's sphere: x, y, depth all in [−1, 1].
    s.forward = -1.0 * light.direction;
    s.origin = center;
    Complete(s.forward, right, up);
    SetRow(s.world_to_light, 0, right / radius, -(right * center) / radius);
    SetRow(s.world_to_light, 1, up / radius, -(up * center) / radius);
    SetRow(s.world_to_light, 2, s.forward / radius, -(s.forward * center) / radius);
    SetRow(s.world_to_light, 3, V3d(0, 0, 0), 1);
    s.depth_scale = 0.5 / radius;
    s.depth_offset = 0.5;
    s.texel = 2 * radius / kSize;
    return s;
  }
  // From the lamp toward the scene's centre, opening just enough for the sphere; a lamp among
  // the objects sees a cone of 120° (what lies outside it is lit).
  s.origin = light.position.ToVector();
  const V3d to_center = center - s.origin;
  const Real distance = to_center.Length();
  s.forward = distance > 0 ? to_center / distance : V3d(0, 0, -1);
  Complete(s.forward, right, up);
  const bool outside = distance > 1.02 * radius;
  const Real half = outside ? std::asin(radius / distance) : PI / 3;
  const Real near = outside ? distance - radius : 0.02 * radius, far = distance + radius;
  const Real focal = 1 / std::tan(half);
  SetRow(s.world_to_light, 0, focal * right, -focal * (right * s.origin));
  SetRow(s.world_to_light, 1, focal * up, -focal * (up * s.origin));
  const Real a = (far + near) / (far - near), b = -2 * far * near / (far - near);
  SetRow(s.world_to_light, 2, a * s.forward, -a * (s.forward * s.origin) + b);
  SetRow(s.world_to_light, 3, s.forward, -(s.forward * s.origin));
  s.depth_scale = 1 / (far - near);
  s.depth_offset = -near / (far - near);
  s.texel = 2 * std::tan(half) / kSize;
  return s;
}

}  // namespace og::frontend
