// BezierCurve2d/3d and RatBezierCurve2d/3d (handbook 2.6): Bézier curves of any degree over
// [0, 1] with de Casteljau evaluation, splitting and enlarging, degree elevation, the
// construction of Figure 2.48, and for the rational kinds weights (0 = a point at infinity).
// Control points are indexed from 0, as in the handbook's listings (GetControlPoint( 0 ) is the
// start point). They are ParamCurve2d / ParamCurve3d successors and have all their methods.
#pragma once
#include <span>
#include <vector>

#include "og/curves/curve_space.h"

namespace og {
namespace curves {
/// The Bézier curves of dimension 2 or 3, integral or rational.
template <class Point, bool Rational>
class Bezier : public CurveSpace<Point>::Base {
 public:
  using Space = CurveSpace<Point>;
  using Vector = typename Space::Vector;
  static constexpr int kDim = Space::kDim;
  static constexpr int kH = kDim + (Rational ? 1 : 0);  // tuple size (homogeneous when rational)
  using H = HPoint<kH>;
  using Space::Base::Draw;

  // Colour, number of points of the first sampling (the handbook's `size`), and pnum control
  // points; og::Error for fewer than 2 points, a non-finite point or a negative weight.
  void Def(const Color& col, int size, int pnum, const Point points[]);
  void Def(const Color& col, int size, int pnum, const Real coords[][kDim]);  // a coordinate array
  void Def(const Color& col, int size, const std::vector<Point>& points);
  // Rational: a weight for each point (all ≥ 0; 0 puts the control point at infinity in its
  // direction, the point's coordinates then giving the direction).
  void Def(const Color& col, int size, int pnum, const Point points[], const Real weights[]);
  void Def(const Color& col, int size, const std::vector<Point>& points, const std::vector<Real>& weights);

  Point CurvePoint(Real u) override;  // de Casteljau; any real u (outside [0, 1] it enlarges)
  Vector FirstDerivative(Real u) override;
  Vector SecondDerivative(Real u) override;
  Vector Derivative(Real u, int order);  // exact, any order

  void Draw(ThinOrThick weight = THIN) const override;
  void DrawControlPolygon(const Color& col, ThinOrThick weight) const;
  void MarkControlPoints(const Color& col, Real r1, Real r2 = 0) const;
  // The de Casteljau points of Figure 2.48 for u: level r (0 … n) holds B_{i,r}, i = 0 … n − r;
  // the last level is the curve point. DrawDeCasteljau draws the polygons of every level and
  // marks their points.
  std::vector<std::vector<Point>> DeCasteljauPoints(Real u) const;
  void DrawDeCasteljau(Real u, const Color& col, ThinOrThick weight, Real mark_radius = 0) const;

  Point GetControlPoint(int i) const;  // 0 … GetPNum( ) − 1
  void SetControlPoint(int i, const Point& p);
  Real GetWeight(int i) const;  // 1 for integral curves
  void SetWeight(int i, Real w);
  int GetPNum() const { return static_cast<int>(core_.b.size()); }
  int GetDegree() const { return core_.Degree(); }

  // Keeps the part over [0, u] or, with second_half, over [u, 1] — then starting at the old end
  // point (ReverseOrder( ) undoes that). u outside [0, 1] enlarges the curve.
  void Split(Real u, bool second_half = false);
  void ElevateDegree(int times);
  void ReverseOrder();
  void ReversePolygon() { ReverseOrder(); }

  // Batch evaluation (Taylor form, vector lanes): the points at sorted or unsorted parameters,
  // or at n parameters evenly from a to b.
  void CurvePoints(std::span<const Real> u, Point* out) const;
  std::vector<Point> CurvePoints(std::span<const Real> u) const;
  std::vector<Point> CurvePoints(Real a, Real b, int n) const;

  const BezierCore<kH>& Core() const { return core_; }

 private:
  void Check(int i, const char* what) const;
  void Changed();  // drops the batch coefficients and refreshes the base class's samples
  H ToH(const Point& p, Real w) const;
  Point FromH(const H& h, bool control) const;
  BezierCore<kH> core_;
  mutable std::vector<Real> taylor_;
  mutable Real center_ = 0.5;
};

}  // namespace curves

using BezierCurve2d = curves::Bezier<P2d, false>;
using BezierCurve3d = curves::Bezier<P3d, false>;
using RatBezierCurve2d = curves::Bezier<P2d, true>;
using RatBezierCurve3d = curves::Bezier<P3d, true>;

}  // namespace og
