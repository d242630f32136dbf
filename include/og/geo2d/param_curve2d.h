/// ParamCurve2d: a parametrised plane curve. Derive from it and write CurvePoint( u ); it then has
/// tangents, normals, curvature, arc length and all the associated curves of handbook 2.1.
#pragma once
#include "og/geo2d/circ2d.h"
#include "og/geo2d/l2d.h"
#include "og/geo2d/str_l2d.h"

namespace og {

class ParamCurve2d : public L2d {
 public:
  Real u1 = 0, u2 = 1;  // the parameter interval (handbook names)

  virtual P2d CurvePoint(Real u) = 0;
  // Derivatives with respect to u. Numerical (Ridders' extrapolation) unless a subclass knows them.
  virtual V2d FirstDerivative(Real u);
  virtual V2d SecondDerivative(Real u);

  // Colour, number of points for the first sampling, and the interval; throws og::Error for
  // n < 2 or u1 >= u2.
  void Def(const Color& col, int n, Real u1, Real u2);

  // Draws the curve, refining the first n samples until it is smooth to a quarter pixel; points
  // where CurvePoint is not finite leave a gap. max_dist > 0: consecutive points farther apart
  // than that are not joined (as across the asymptote of a hyperbola).
  void Draw(ThinOrThick weight = THIN) const override;
  void Draw(ThinOrThick weight, Real max_dist);
  // Recomputes the points from CurvePoint (after the curve changed).
  void Update();

  V2d TangentVector(Real u) { return FirstDerivative(u); }
  V2d NormalVector(Real u);  // unit normal: the tangent's direction turned through +90°
  // The tangent at CurvePoint( u ), oriented along increasing u. Virtual: a ClassCurve2d is
  // given by its tangents.
  virtual StrL2d Tangent(Real u);
  StrL2d Normal(Real u);
  Real Curvature(Real u);          // signed: positive where the curve turns left
  Real RadiusOfCurvature(Real u);  // 1 / |curvature|; infinite at inflections
  P2d CurvatureCenter(Real u);     // the point of the evolute
  Circ2d OsculatingCircle(const Color& col, Real u);
  // Arc length from a to b (negative for b < a), Gauss–Legendre on `accuracy` sub-intervals.
  Real ArcLength(Real a, Real b, int accuracy = 300);

  // The associated curves, sampled at evolute.Size( ) parameters from u1 to u2 into the L2d
  // (give it its size with L2d::Def first, as in the handbook).
  void GetEvolute(Real u1, Real u2, L2d& evolute);
  void GetCata(const P2d& pole, Real u1, Real u2, L2d& catacaustic);   // light from the pole
  void GetCata(const V2d& dir, Real u1, Real u2, L2d& catacaustic);    // parallel light in direction dir
  void GetPedal(const P2d& pole, Real u1, Real u2, L2d& pedal);
  void GetOrtho(const P2d& pole, Real u1, Real u2, L2d& orthonomic);
  void GetAntiPedal(const P2d& pole, Real u1, Real u2, L2d& antipedal);
  void GetAntiOrtho(const P2d& pole, Real u1, Real u2, L2d& antiorthonomic);
  void GetInvolute(Real param_value, Real u1, Real u2, L2d& involute);
  void GetOffset(Real distance, Real u1, Real u2, L2d& offset);

 protected:
  Real Step() const;  // first step of the numerical derivatives
  // The envelope point of the line family through point(u) with direction dir(u); *turn gets
  // r × r', whose change of sign between neighbours means the envelope passed through infinity.
  template <class PointF, class DirF>
  P2d Envelope(Real u, PointF point, DirF dir, Real* turn = nullptr);
  template <class F>
  void Sample(Real a, Real b, L2d& out, F f);
  // Samples an envelope; of two neighbours on either side of a point at infinity, the farther
  // becomes a gap, so that no chord is drawn across the picture.
  template <class PointF, class DirF>
  void SampleEnvelope(Real a, Real b, L2d& out, PointF point, DirF dir);

 private:
  std::vector<P2d> Refined() const;
  Real max_dist_ = -1;
};

}  // namespace og
