#include "og/draw/view.h"

#include <algorithm>
#include <cmath>

#include "og/core/error.h"

namespace og {

const char* View::Name() const {
  if (kind == TwoD) return "2D";
  return camera.ortho ? "Ortho3d" : "Perspective";
}

Real View::PixelsPerUnit(int width, int height) const {
  const Real w = window.x2 - window.x1, h = window.y2 - window.y1;
  return std::min(width / w, height / h) / kWindowMargin;
}

Window2d View::VisibleWindow(int width, int height) const {
  const Real s = PixelsPerUnit(width, height);
  const Real cx = 0.5 * (window.x1 + window.x2), cy = 0.5 * (window.y1 + window.y2);
  const Real hw = 0.5 * width / s, hh = 0.5 * height / s;
  return {cx - hw, cx + hw, cy - hh, cy + hh};
}

void Camera::Basis(V3d& right, V3d& top, V3d& forward) const {
  V3d f = target - eye;
  if (!(f.Length() > 0)) throw Error("Camera: the eye point equals the target point");
  forward = f.Normalized();
  V3d u = up;
  if ((forward ^ u).Length() < 1e-9) u = V3d(0, 1, 0);  // looking straight down the up direction
  right = (forward ^ u).Normalized();
  top = right ^ forward;
}

Real Camera::HalfHeightAtTarget() const {
  return ortho ? ortho_height / 2 : eye.Distance(target) * std::tan(Arc(fov_degrees) / 2);
}

void Camera::NearFar(Real& near, Real& far) const {
  const Real distance = eye.Distance(target);
  const Real closest = std::max(distance * 0.01, 1e-3);  // a perspective needs near > 0
  near = closest;
  far = distance * 100 + 1000;
  if (!has_depth_range) return;
  near = distance - depth_max;
  far = distance - depth_min;
  if (!ortho) near = std::max(near, closest);
  if (!(far > near)) far = near + 1e-3;  // a slab behind the eye: nothing to see, but no NaN
}

namespace {

Mat4 LookAt(const Camera& c) {
  V3d s, u, f;
  c.Basis(s, u, f);
  Mat4 r = Mat4::Identity();
  r.m[0] = {s.x, s.y, s.z, -(s * c.eye.ToVector())};
  r.m[1] = {u.x, u.y, u.z, -(u * c.eye.ToVector())};
  r.m[2] = {-f.x, -f.y, -f.z, f * c.eye.ToVector()};
  return r;
}

}  // namespace

Mat4 View::WorldToClip(int width, int height) const {
  const Real aspect = static_cast<Real>(width) / height;
  if (kind == TwoD) {
    const Window2d v = VisibleWindow(width, height);
    Mat4 r = Mat4::Identity();
    r.m[0][0] = 2 / (v.x2 - v.x1);
    r.m[0][3] = -(v.x2 + v.x1) / (v.x2 - v.x1);
    r.m[1][1] = 2 / (v.y2 - v.y1);
    r.m[1][3] = -(v.y2 + v.y1) / (v.y2 - v.y1);
    r.m[2][2] = -1;  // z toward the viewer is in front
    return r;
  }
  Real near, far;
  camera.NearFar(near, far);
  Mat4 p;
  if (camera.ortho) {
    const Real h = camera.ortho_height / 2, w = h * aspect;
    p = Mat4::Identity();
    p.m[0][0] = 1 / w;
    p.m[1][1] = 1 / h;
    p.m[2][2] = -2 / (far - near);
    p.m[2][3] = -(far + near) / (far - near);
  } else {
    const Real t = 1 / std::tan(Arc(camera.fov_degrees) / 2);
    p.m[0][0] = t / aspect;
    p.m[1][1] = t;
    p.m[2][2] = -(far + near) / (far - near);
    p.m[2][3] = -2 * far * near / (far - near);
    p.m[3][2] = -1;
  }
  return p * LookAt(camera);
}

P3d View::ToPixel(const P3d& world, int width, int height) const {
  const Vec4 c = WorldToClip(width, height).Apply(world);
  const Real x = c.x / c.w, y = c.y / c.w, z = c.z / c.w;
  return {(x + 1) * 0.5 * width, (1 - y) * 0.5 * height, z};
}

}  // namespace og
