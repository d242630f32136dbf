/// EquiangularSpiral: the logarithmic spiral r(φ) = radius · e^(parameter · φ) as a ParamCurve2d, with
/// its arc length in closed form and the motion that rolls it along a line without slipping
/// (handbook 2.2, Example 2.17, "rolling_snail").
#pragma once
#include "og/geo2d/param_curve2d.h"
#include "og/kinematics/motion2d.h"

namespace og {

class EquiangularSpiral : public ParamCurve2d {
 public:
  // n points for the first sampling, φ from t0 to t1 (radians). Throws og::Error for a radius or
  // parameter that is not positive.
  void Def(const Color& col, int n, Real radius, Real parameter, Real t0, Real t1);

  P2d CurvePoint(Real t) override;
  V2d FirstDerivative(Real t) override;
  V2d SecondDerivative(Real t) override;
  Real Radius() const { return rad_; }
  Real Parameter() const { return par_; }
  // The angle between the radius vector and the tangent, the same everywhere: atan(1 / parameter), degrees.
  Real TangentAngle() const;
  // The arc length from φ = t0 to φ = t1 (closed form).
  Real ExactArcLength(Real t0, Real t1) const;
  // The parameter t1 with ExactArcLength(t0, t1) = dist (the handbook's ParamValue).
  Real ParamValue(Real t0, Real dist) const;
  // The position of the spiral that has rolled the arc from φ = 0 to ParamValue( 0, dist ) along a
  // line: the curve point there goes to V and its tangent to the direction v (the line's), the
  // curve lying on the left of the line.
  Motion2d RollingMotion(Real dist, const P2d& V, const V2d& v);

 private:
  Real rad_ = 1, par_ = 0.2;
};

}  // namespace og
