// ParamCurve3d: a parametrised space curve. Derive from it and write CurvePoint( u ); it then has
// the moving frame (tangent, principal normal, binormal), curvature, torsion, arc length, the
// osculating plane and circle, and adaptive drawing.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class ParamCurve3d {
 public:
  Real u1 = 0, u2 = 1;  // the parameter interval (handbook names)

  virtual ~ParamCurve3d() = default;
  virtual P3d CurvePoint(Real u) = 0;
  // Derivatives with respect to u. Numerical (Ridders' extrapolation) unless a subclass knows them.
  virtual V3d FirstDerivative(Real u);
  virtual V3d SecondDerivative(Real u);
  virtual V3d ThirdDerivative(Real u);

  // Colour, number of points of the first sampling and the interval; og::Error for n < 2 or u1 ≥ u2.
  void Def(const Color& col, int n, Real u1, Real u2);
  // Draws the curve, refining the first n samples until it is smooth to a tenth of a pixel;
  // points where CurvePoint is not finite leave a gap.
  virtual void Draw(ThinOrThick weight = THIN) const;
  void Draw(const Color& col, ThinOrThick weight) const;

  int Size() const { return n_; }
  const Color& GetColor() const { return color_; }
  void SetColor(const Color& col) { color_ = col; }

  V3d TangentVector(Real u) { return FirstDerivative(u); }
  StrL3d Tangent(Real u);
  V3d PrincipalNormal(Real u);  // unit vector toward the centre of curvature
  V3d Binormal(Real u);         // unit vector tangent × principal normal
  Plane OsculatingPlane(Real u);
  Real Curvature(Real u);  // non-negative; og::Error where the velocity vanishes
  Real Torsion(Real u);    // og::Error where the curvature vanishes
  P3d CurvatureCenter(Real u);
  Real ArcLength(Real a, Real b, int accuracy = 300);

 protected:
  Real Step() const { return 1e-3 * (u2 - u1 > 0 ? u2 - u1 : 1); }
  // The sampled chain Draw shows (gaps as non-finite points).
  std::vector<P3d> Refined() const;
  Color color_ = Black;
  int n_ = 200;
};

}  // namespace og
