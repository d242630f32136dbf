#include "og/geo3d/surf_of_revol.h"

#include <algorithm>
#include <cmath>

#include "og/core/error.h"
#include "og/core/finite.h"

namespace og {

void SurfOfRevol::Def(const Color& col, bool /*show_meridian*/, int n, const CubicSpline3d& m, Real angle1, Real angle2,
                      const StrL3d& axis) {
  if (m.Size() < 2) throw Error("SurfOfRevol::Def: the meridian has no points (Def it first)");
  meridian_ = m;
  axis_ = axis;
  ParamSurface::Def(col, std::max(2, 4 * m.Size()), std::max(2, n), 0, 1, angle1, angle2);
}

P3d SurfOfRevol::SurfacePoint(Real u, Real v) { return Rotated(meridian_.CurvePoint(u), axis_, v); }

namespace {

// Whether [a1, a2] covers the full turn `turn` (degrees or radians), up to rounding.
bool FullTurn(Real a1, Real a2, Real turn) { return std::fabs(a2 - a1) >= turn * (1 - 1e-9); }

// Whether [a1, a2] is [b1, b2], up to rounding.
bool Same(Real a1, Real a2, Real b1, Real b2) { return std::fabs(a1 - b1) <= 1e-9 && std::fabs(a2 - b2) <= 1e-9; }

}  // namespace

std::optional<Shape> SurfOfRevol::NativeShape() const {
  if (!FullTurn(v1, v2, 360)) return std::nullopt;
  const V3d d = axis_.GetDir();
  V3d e1 = Xdir - (Xdir * d) * d;
  if (e1.Length() < 1e-6) e1 = Ydir - (Ydir * d) * d;
  e1 = e1.Normalized();
  const V3d e2 = d ^ e1;
  const P3d origin = axis_.GetPoint();
  // The meridian as (distance from the axis, height along it), four times as dense as the mesh.
  RevolutionShape revolution;
  const int n = std::max(32, 4 * n1_);
  for (int i = 0; i <= n; ++i) {
    const V3d p = meridian_.CurvePoint(u1 + (u2 - u1) * i / n) - origin;
    const Real h = p * d;
    revolution.meridian.emplace_back((p - h * d).Length(), h);
  }
  Shape shape{revolution, Mat4::Identity()};
  for (int r = 0; r < 3; ++r) {
    const auto row = static_cast<std::size_t>(r);
    const Real o[3] = {origin.x, origin.y, origin.z};
    const Real c0[3] = {e1.x, e1.y, e1.z}, c1[3] = {e2.x, e2.y, e2.z}, c2[3] = {d.x, d.y, d.z};
    shape.to_world.m[row] = {c0[r], c1[r], c2[r], o[r]};
  }
  return shape;
}

void Sphere::Def(const Color& col, const P3d& center, Real radius, int n) {
  if (!(radius > 0) || !std::isfinite(radius)) throw Error("Sphere::Def: the radius must be positive and finite");
  if (!Finite(center)) throw Error("Sphere::Def: the centre must be a finite point");
  center_ = center;
  radius_ = radius;
  ParamSurface::Def(col, n, 2 * n, -PI_2, PI_2, 0, 2 * PI);
}

P3d Sphere::SurfacePoint(Real u, Real v) {
  return center_ + radius_ * V3d(std::cos(u) * std::cos(v), std::cos(u) * std::sin(v), std::sin(u));
}

V3d Sphere::NormalVector(Real u, Real v) { return V3d(std::cos(u) * std::cos(v), std::cos(u) * std::sin(v), std::sin(u)); }

void Sphere::FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  const Real cu = std::cos(u), su_ = std::sin(u), cv = std::cos(v), sv_ = std::sin(v);
  su = radius_ * V3d(-su_ * cv, -su_ * sv_, cu);
  sv = radius_ * V3d(-cu * sv_, cu * cv, 0);
}

void Sphere::SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) {
  const Real cu = std::cos(u), su_ = std::sin(u), cv = std::cos(v), sv_ = std::sin(v);
  suu = -radius_ * V3d(cu * cv, cu * sv_, su_);
  suv = radius_ * V3d(su_ * sv_, -su_ * cv, 0);
  svv = -radius_ * V3d(cu * cv, cu * sv_, 0);
}

std::optional<Shape> Sphere::NativeShape() const {
  if (!Same(u1, u2, -PI_2, PI_2) || !FullTurn(v1, v2, 2 * PI)) return std::nullopt;
  return Shape{SphereShape{center_, radius_}, Mat4::Identity()};
}

void Torus::Def(const Color& col, const P3d& center, Real R, Real r, int n1, int n2) {
  if (!(R > 0) || !(r > 0) || !std::isfinite(R) || !std::isfinite(r))
    throw Error("Torus::Def: both radii must be positive and finite");
  if (!Finite(center)) throw Error("Torus::Def: the centre must be a finite point");
  center_ = center;
  R_ = R;
  r_ = r;
  ParamSurface::Def(col, n1, n2, 0, 2 * PI, 0, 2 * PI);
}

P3d Torus::SurfacePoint(Real u, Real v) {
  const Real d = R_ + r_ * std::cos(v);
  return center_ + V3d(d * std::cos(u), d * std::sin(u), r_ * std::sin(v));
}

void Torus::FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  const Real d = R_ + r_ * std::cos(v), cu = std::cos(u), s = std::sin(u);
  su = V3d(-d * s, d * cu, 0);
  sv = r_ * V3d(-std::sin(v) * cu, -std::sin(v) * s, std::cos(v));
}

void Torus::SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) {
  const Real d = R_ + r_ * std::cos(v), cu = std::cos(u), s = std::sin(u);
  suu = V3d(-d * cu, -d * s, 0);
  suv = r_ * std::sin(v) * V3d(s, -cu, 0);
  svv = -r_ * V3d(std::cos(v) * cu, std::cos(v) * s, std::sin(v));
}

std::optional<Shape> Torus::NativeShape() const {
  if (!FullTurn(u1, u2, 2 * PI) || !FullTurn(v1, v2, 2 * PI)) return std::nullopt;
  return Shape{TorusShape{R_, r_}, Mat4::Translation(center_.ToVector())};
}

}  // namespace og
