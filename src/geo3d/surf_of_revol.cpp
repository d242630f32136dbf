#include "og/geo3d/surf_of_revol.h"

#include "og/core/error.h"

namespace og {

void SurfOfRevol::Def(const Color& col, bool /*show_meridian*/, int n, const CubicSpline3d& m, Real angle1, Real angle2,
                      const StrL3d& axis) {
  if (m.Size() < 2) throw Error("SurfOfRevol::Def: the meridian has no points (Def it first)");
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

}  // namespace og
