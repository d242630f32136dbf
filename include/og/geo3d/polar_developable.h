// PolarDevelopable and RectifyingDevelopable: the developable surfaces of a space curve's moving
// frame (handbook 5.3). The polar developable is the envelope of the normal planes, ruled by the
// polar axes (through the centre of curvature along the binormal); its edge of regression is the
// locus of the osculating spheres' centres and the evolutes are its geodesics. The rectifying
// developable envelopes the rectifying planes, ruled along the Darboux vector; on it the curve is
// a geodesic. u is the curve's parameter, v the signed distance along the generator.
#pragma once
#include "og/geo3d/param_curve3d.h"
#include "og/geo3d/param_surface.h"

namespace og {
/// The polar developable of a space curve: the envelope of its normal planes.
class PolarDevelopable : public ParamSurface {
 public:
  // The curve must outlive the surface; og::Error for an empty v interval or n < 2.
  void Def(const Color& col, ParamCurve3d& curve, int n1, int n2, Real v1, Real v2);
  P3d SurfacePoint(Real u, Real v) override;
  V3d NormalVector(Real u, Real v) override;  // the tangent of the curve: the normal plane is tangent
  void GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) override;

 private:
  ParamCurve3d* curve_ = nullptr;
};
/// The rectifying developable of a space curve: the envelope of its rectifying planes.
class RectifyingDevelopable : public ParamSurface {
 public:
  void Def(const Color& col, ParamCurve3d& curve, int n1, int n2, Real v1, Real v2);
  P3d SurfacePoint(Real u, Real v) override;
  V3d NormalVector(Real u, Real v) override;  // the principal normal of the curve
  void GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) override;

 private:
  ParamCurve3d* curve_ = nullptr;
};

}  // namespace og
