#include "og/kinematics/equiangular_spiral.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

void EquiangularSpiral::Def(const Color& col, int n, Real radius, Real parameter, Real t0, Real t1) {
  if (!(radius > 0) || !std::isfinite(radius)) throw Error("EquiangularSpiral::Def: the radius must be positive");
  if (!(parameter > 0) || !std::isfinite(parameter))
    throw Error("EquiangularSpiral::Def: the parameter must be positive");
  rad_ = radius;
  par_ = parameter;
  ParamCurve2d::Def(col, n, t0, t1);
}

P2d EquiangularSpiral::CurvePoint(Real t) {
  const Real r = rad_ * std::exp(par_ * t);
  return P2d(r * std::cos(t), r * std::sin(t));
}

V2d EquiangularSpiral::FirstDerivative(Real t) {
  const Real r = rad_ * std::exp(par_ * t), c = std::cos(t), s = std::sin(t);
  return V2d(r * (par_ * c - s), r * (par_ * s + c));
}

V2d EquiangularSpiral::SecondDerivative(Real t) {
  const Real r = rad_ * std::exp(par_ * t), c = std::cos(t), s = std::sin(t);
  const Real a = par_ * par_ - 1, b = 2 * par_;
  return V2d(r * (a * c - b * s), r * (a * s + b * c));
}

Real EquiangularSpiral::TangentAngle() const { return Deg(std::atan(1 / par_)); }

Real EquiangularSpiral::ExactArcLength(Real t0, Real t1) const {
  return rad_ * std::sqrt(1 + par_ * par_) / par_ * (std::exp(par_ * t1) - std::exp(par_ * t0));
}

Real EquiangularSpiral::ParamValue(Real t0, Real dist) const {
  const Real k = rad_ * std::sqrt(1 + par_ * par_);
  const Real inner = k * std::exp(par_ * t0) + dist * par_;
  if (!(inner > 0)) throw Error("EquiangularSpiral::ParamValue: the arc before t0 is shorter than the distance");
  return std::log(inner / k) / par_;
}

Motion2d EquiangularSpiral::RollingMotion(Real dist, const P2d& V, const V2d& v) {
  const Real t = ParamValue(0, dist);
  const P2d T = CurvePoint(t);
  // The spiral turns left (towards its pole) along increasing φ; rolling forward along v, the
  // point of contact moves along the curve with φ, so the tangent (towards increasing φ) goes to v.
  return Motion2d::FromTwoPoints(T, T + FirstDerivative(t), V, V + v);
}

}  // namespace og
