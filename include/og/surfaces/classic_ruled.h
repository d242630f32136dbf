// Classic ruled surfaces: the Möbius strip, Plücker's conoid, the helicoid and the tangent
// developable of a space curve — each a RuledSurface with its generators and striction curve.
#pragma once
#include <cmath>

#include "og/geo3d/param_curve3d.h"
#include "og/surfaces/ruled_surface.h"

namespace og {

/// The centre circle of radius R in z = 0, the generator turning half a time about the circle's
/// tangent in one round: u in [0, 2π], v in [−width/2, width/2]. One-sided: the normal comes
/// back reversed after one round.
class MoebiusStrip : public RuledSurface {
 public:
  void Def(const Color& col, Real R, Real width, int n1 = 80, int n2 = 10);
  P3d DirectrixPoint(Real u) override;
  V3d DirectionVector(Real u) override;

 private:
  Real R_ = 4;
};

/// Plücker's conoid z = c sin( n φ ) in cylinder coordinates: the generators meet the z-axis at
/// right angles, at the height c sin( n u ) for the direction angle u; v in [−radius, radius].
/// n = 2 is the classical cylindroid.
class PlueckerConoid : public RuledSurface {
 public:
  void Def(const Color& col, Real c, Real radius, int n = 2, int n1 = 120, int n2 = 20);
  P3d DirectrixPoint(Real u) override { return P3d(0, 0, c_ * std::sin(n_ * u)); }
  V3d DirectionVector(Real u) override { return V3d(std::cos(u), std::sin(u), 0); }

 private:
  Real c_ = 3;
  int n_ = 2;
};

/// The right helicoid ( v cos u, v sin u, p u ): generators through the z-axis, parameter
/// p = pitch / 2π; u the angle in [u1, u2], v in [−radius, radius].
class Helicoid : public RuledSurface {
 public:
  void Def(const Color& col, Real p, Real radius, Real u1, Real u2, int n1 = 80, int n2 = 16);
  P3d DirectrixPoint(Real u) override { return P3d(0, 0, p_ * u); }
  V3d DirectionVector(Real u) override { return V3d(std::cos(u), std::sin(u), 0); }

 private:
  Real p_ = 1;
};

/// The tangent developable of a space curve: the surface of its tangents, v the distance along
/// the unit tangent. The curve must outlive it.
class TangentDevelopable : public RuledSurface {
 public:
  void Def(const Color& col, ParamCurve3d& curve, Real v1, Real v2, int n1 = 100, int n2 = 16);
  P3d DirectrixPoint(Real u) override { return curve_->CurvePoint(u); }
  V3d DirectionVector(Real u) override;

 private:
  ParamCurve3d* curve_ = nullptr;
};

}  // namespace og
