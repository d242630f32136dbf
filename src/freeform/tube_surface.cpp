#include "og/freeform/tube_surface.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "og/core/error.h"

namespace og {

namespace {

// The circle of radius r about the origin in the plane z = 0, (r cos v, −r sin v, 0) for v in
// [0, 2π]: clockwise seen from +z, so that S_u × S_v of the pipe points outward.
class CircleCurve : public ParamCurve3d {
 public:
  explicit CircleCurve(Real r) : r_(r) { Def(Black, 64, 0, 2 * PI); }
  P3d CurvePoint(Real v) override { return P3d(r_ * std::cos(v), -r_ * std::sin(v), 0); }
  V3d FirstDerivative(Real v) override { return V3d(-r_ * std::sin(v), -r_ * std::cos(v), 0); }
  V3d SecondDerivative(Real v) override { return V3d(-r_ * std::cos(v), r_ * std::sin(v), 0); }
  V3d ThirdDerivative(Real v) override { return V3d(r_ * std::sin(v), r_ * std::cos(v), 0); }

 private:
  Real r_;
};

}  // namespace

void TubeSurface::Def(const Color& col, int n1, int n2, ParamCurve3d& path, Real radius, SweepFrame frame,
                      int frames) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw Error("TubeSurface::Def: the radius must be positive, got " + std::to_string(radius));
  auto circle = std::make_shared<CircleCurve>(radius);
  DefPath("TubeSurface::Def", col, n1, n2, path, *circle, frame, 0, 1, frames);
  owned_profile_ = std::move(circle);
  radius_ = radius;
  folds_ = radius > MinimalRadiusOfCurvature();
  if (folds_)
    std::fprintf(stderr,
                 "TubeSurface::Def: warning: the radius %g exceeds the path's radius of curvature %g at u = %g; the "
                 "pipe folds there\n",
                 radius, MinimalRadiusOfCurvature(), min_radius_u_);
}

}  // namespace og
