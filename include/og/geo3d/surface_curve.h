/// SurfaceCurve: the curve ( u( t ), v( t ) ) of the parameter plane mapped onto a surface, a
/// ParamCurve3d with everything that has (tangent, curvature, arc length, adaptive drawing), and
/// its geodesic and normal curvature with respect to the surface.
#pragma once
#include <functional>

#include "og/core/p2d.h"
#include "og/geo3d/param_curve3d.h"
#include "og/geo3d/param_surface.h"

namespace og {

class SurfaceCurve : public ParamCurve3d {
 public:
  using ParameterFunction = std::function<P2d(Real)>;
  // The surface must outlive the curve. og::Error for n < 2, t1 ≥ t2 or an empty function.
  void Def(const Color& col, ParamSurface& surface, ParameterFunction uv, int n, Real t1, Real t2);
  // A user subclass may instead override ParameterPoint.
  void Def(const Color& col, ParamSurface& surface, int n, Real t1, Real t2);
  virtual P2d ParameterPoint(Real t);
  P3d CurvePoint(Real t) override;  // the placed surface point at ParameterPoint( t )

  // κ_n = II( c', c' ) / I( c', c' ) and κ_g = det( n, c', c'' ) / |c'|³ with the surface's
  // normal n; κ² = κ_n² + κ_g².
  Real NormalCurvature(Real t);
  Real GeodesicCurvature(Real t);
  // Drawn a little in front of the surface (negative offset: 10·DefaultOffset( )).
  void DrawOnSurface(ThinOrThick weight = THIN, Real offset = -1) const;

 private:
  ParamSurface* surface_ = nullptr;
  ParameterFunction uv_;
};

}  // namespace og
