#include "og/surfaces/helicoid_catenoid.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

void Catenoid::Def(const Color& col, Real c, Real h, int n1, int n2) {
  if (!(c > 0) || !(h > 0)) throw Error("Catenoid::Def: needs c > 0 and h > 0");
  c_ = c;
  ParamSurface::Def(col, n1, n2, 0, 2 * PI, -h, h);
}

P3d Catenoid::SurfacePoint(Real u, Real v) {
  const Real r = c_ * std::cosh(v / c_);
  return P3d(r * std::cos(u), r * std::sin(u), v);
}

void HelicoidCatenoid::Def(const Color& col, Real c, Real h, Real theta_degrees, int n1, int n2) {
  if (!(c > 0) || !(h > 0)) throw Error("HelicoidCatenoid::Def: needs c > 0 and h > 0");
  c_ = c;
  theta_ = Arc(theta_degrees);
  ParamSurface::Def(col, n1, n2, -PI, PI, -h, h);
}

P3d HelicoidCatenoid::SurfacePoint(Real u, Real v) {
  const Real a = std::cos(theta_), b = std::sin(theta_);
  const Real sh = std::sinh(v), ch = std::cosh(v), su = std::sin(u), cu = std::cos(u);
  return P3d(c_ * (a * sh * su + b * ch * cu), c_ * (-a * sh * cu + b * ch * su), c_ * (a * u + b * v));
}

void HelicoidCatenoid::FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  const Real a = std::cos(theta_), b = std::sin(theta_);
  const Real sh = std::sinh(v), ch = std::cosh(v), s = std::sin(u), cu = std::cos(u);
  su = c_ * V3d(a * sh * cu - b * ch * s, a * sh * s + b * ch * cu, a);
  sv = c_ * V3d(a * ch * s + b * sh * cu, -a * ch * cu + b * sh * s, b);
}

}  // namespace og
