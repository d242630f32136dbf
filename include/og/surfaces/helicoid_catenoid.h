// The catenoid and the helicoid–catenoid family: x_θ = cos θ · H + sin θ · C with the helicoid
// H( u, v ) = c ( sinh v sin u, −sinh v cos u, u ) and the catenoid C( u, v ) = c ( cosh v cos u,
// cosh v sin u, v ): for every θ a minimal surface with the same first fundamental form
// E = G = c² cosh² v, F = 0 — the helicoid bent into the catenoid without stretching.
#pragma once
#include "og/geo3d/param_surface.h"

namespace og {

/// The catenoid ( c cosh( v / c ) cos u, c cosh( v / c ) sin u, v ), v in [−h, h].
class Catenoid : public ParamSurface {
 public:
  void Def(const Color& col, Real c, Real h, int n1 = 60, int n2 = 20);
  P3d SurfacePoint(Real u, Real v) override;

 private:
  Real c_ = 1;
};
/// The isometric deformation of the helicoid into the catenoid.
class HelicoidCatenoid : public ParamSurface {
 public:
  // θ in degrees: 0 the helicoid, 90 the catenoid; u in [−π, π], v in [−h, h].
  void Def(const Color& col, Real c, Real h, Real theta_degrees, int n1 = 60, int n2 = 20);
  void SetAngle(Real theta_degrees) { theta_ = Arc(theta_degrees); }
  Real GetAngle() const { return Deg(theta_); }
  P3d SurfacePoint(Real u, Real v) override;
  void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) override;

 private:
  Real c_ = 1, theta_ = 0;
};

}  // namespace og
