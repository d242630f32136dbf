#include "og/geo3d/surf_of_revol.h"

#include "og/core/error.h"

namespace og {

void SurfOfRevol::Def(const Color& col, bool /*show_meridian*/, int n, const CubicSpline3d& m, Real angle1, Real angle2,
                      const StrL3d& axis) {
  meridian_ = m;
  axis_ = axis;
  ParamSurface::Def(col, std::max(2, 4 * m.Size()), std::max(2, n), 0, 1, angle1, angle2);
}

P3d SurfOfRevol::SurfacePoint(Real u, Real v) { return Rotated(meridian_.CurvePoint(u), axis_, v); }

void Sphere::Def(const Color& col, const P3d& center, Real radius, int n) {
  if (!(radius > 0)) throw Error("Sphere::Def: the radius must be positive");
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

void Torus::Def(const Color& col, const P3d& center, Real R, Real r, int n1, int n2) {
  if (!(R > 0) || !(r > 0)) throw Error("Torus::Def: both radii must be positive");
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

}  // namespace og
