/// ParamCurve3d: a parametrised space curve. Derive from it and write CurvePoint( u ); it then has
/// the moving frame (tangent, principal normal, binormal), curvature, torsion, arc length, the
/// osculating plane and circle, and adaptive drawing.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class Circ3d;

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

  // The differential geometry of space curves (handbook 5.3; defined in param_curve3d_frenet.cpp).
  // The moving (Frenet) frame: unit tangent, principal normal and binormal; og::Error where the
  // curve has no osculating plane.
  void FrenetFrame(Real u, V3d& tangent, V3d& normal, V3d& binormal);
  Real RadiusOfCurvature(Real u);    // ρ = 1 / κ; og::Error where the curvature vanishes
  // dρ/ds, the change of the radius of curvature per arc length (from the third derivative).
  Real RadiusOfCurvatureChange(Real u);
  // The Darboux vector τ T + κ B: the angular velocity of the moving frame per arc length, the
  // direction of the rectifying developable's generators.
  V3d DarbouxVector(Real u);
  Plane NormalPlane(Real u);      // through the curve point, normal to the tangent
  Plane RectifyingPlane(Real u);  // spanned by tangent and binormal
  // The polar axis: through the centre of curvature in the direction of the binormal (the
  // generator of the polar developable, the envelope of the normal planes).
  StrL3d PolarAxis(Real u);
  // The osculating circle, in the osculating plane about the centre of curvature (n points).
  Circ3d OsculatingCircle(const Color& col, Real u, int n = 100);
  // The osculating sphere (four-point contact): centre P + ρ N + (ρ' / τ) B and radius
  // sqrt( ρ² + ( ρ' / τ )² ), ρ' = dρ/ds; og::Error where the torsion vanishes (the sphere
  // degenerates to a plane).
  P3d OsculatingSphereCenter(Real u);
  Real OsculatingSphereRadius(Real u);
  // The moving frame drawn at CurvePoint( u ): tangent red, principal normal green, binormal
  // blue, each `length` long with an arrow head.
  void DrawFrenetFrame(Real u, Real length, ThinOrThick weight);

 protected:
  Real Step() const { return 1e-3 * (u2 - u1 > 0 ? u2 - u1 : 1); }
  // The sampled chain Draw shows (gaps as non-finite points).
  std::vector<P3d> Refined() const;
  Color color_ = Black;
  int n_ = 200;
};

}  // namespace og
