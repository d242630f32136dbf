// NUBS2d/3d and NURBS2d/3d (handbook 2.6): B-spline curves of order k with non-uniform knots,
// integral or rational (weights ≥ 0). Two defining methods as in the handbook — knots and
// points, or points, continuity class and `closed` — and a third that interpolates given
// points with chord-length parameters. de Boor evaluation, exact derivatives, knot insertion,
// and batch evaluation span by span on vector lanes (Draw uses it).
// Knots and control points are indexed from 0, as in the handbook (GetKnot( 0 ) is t_0).
#pragma once
#include <span>
#include <vector>

#include "og/curves/curve_space.h"

namespace og {
namespace curves {
/// The B-spline curves (NUBS, NURBS) of dimension 2 or 3, integral or rational.
template <class Point, bool Rational>
class BSpline : public CurveSpace<Point>::Base {
 public:
  using Space = CurveSpace<Point>;
  using Vector = typename Space::Vector;
  static constexpr int kDim = Space::kDim;
  static constexpr int kH = kDim + (Rational ? 1 : 0);
  using H = HPoint<kH>;
  using Space::Base::Draw;

  // The handbook's first method: knum knots t_0 … t_{knum−1} and pnum control points; the order
  // is k = knum − pnum. og::Error when the counts do not fit, the knots decrease, …
  void Def(const Color& col, int size, int knum, const Real knots[], int pnum, const Point points[]);
  // The second: the knots are chosen for C^continuity (order continuity + 2); open curves get
  // k-fold end knots (they start and end at the end points, tangent to the end edges), closed
  // ones repeat the points periodically over uniform knots.
  void Def(const Color& col, int size, int pnum, const Point points[], int continuity, bool closed = false);
  // NURBS: the same with a weight for each control point (≥ 0).
  void Def(const Color& col, int size, int knum, const Real knots[], int pnum, const Point points[],
           const Real weights[]);
  void Def(const Color& col, int size, int pnum, const Point points[], const Real weights[], int continuity,
           bool closed = false);
  // General form: order, knots and control points (and weights for NURBS; empty = all 1).
  void Def(const Color& col, int size, int order, const std::vector<Real>& knots, const std::vector<Point>& points,
           const std::vector<Real>& weights = {});
  // The spline of class C^continuity through the pnum points (chord-length parameters, averaged
  // clamped knots), with its parameters running from 0 to 1; GetInterpolationParameter( i ) is
  // the parameter of point i.
  void DefInterpolating(const Color& col, int size, int pnum, const Point points[], int continuity);
  Real GetInterpolationParameter(int i) const;

  Point CurvePoint(Real u) override;  // de Boor; closed curves take any u (periodic)
  Vector FirstDerivative(Real u) override;
  Vector SecondDerivative(Real u) override;
  Vector Derivative(Real u, int order);  // exact, any order (zero above the degree)

  void Draw(ThinOrThick weight = THIN) const override;
  void DrawControlPolygon(const Color& col, ThinOrThick weight) const;
  void MarkControlPoints(const Color& col, Real r1, Real r2 = 0) const;

  Real GetKnot(int i) const;
  Point GetControlPoint(int i) const;
  void SetControlPoint(int i, const Point& p);
  Real GetWeight(int i) const;  // 1 for NUBS
  void SetWeight(int i, Real w);
  int GetKnotNum() const { return core_.KnotNum(); }
  int GetPointNum() const { return core_.PointNum(); }
  int GetOrder() const { return core_.Order(); }
  bool IsClosed() const { return closed_; }
  // The B-spline basis function N_i^k( u ) of this curve's knots (Cox–de Boor recursion).
  Real BaseFunction(int i, Real u) const;
  // Inserts the knot u (Boehm's algorithm): one more control point, the same curve.
  void InsertKnot(Real u);

  // Batch evaluation: points for sorted parameters, or for n parameters evenly from a to b.
  void CurvePoints(std::span<const Real> u, Point* out) const;
  std::vector<Point> CurvePoints(std::span<const Real> u) const;
  void CurvePoints(Real a, Real b, int n, Point* out) const;
  std::vector<Point> CurvePoints(Real a, Real b, int n) const;
  // The first derivatives at sorted parameters, batch-wise like CurvePoints.
  void FirstDerivatives(std::span<const Real> u, Vector* out) const;
  std::vector<Vector> FirstDerivatives(std::span<const Real> u) const;

  const BSplineCore<kH>& Core() const { return core_; }

 private:
  void Check(int i, int size, const char* what) const;
  void CheckDefined(const char* what) const;
  H ToH(const Point& p, Real w) const;
  Point FromH(const H& h, bool control) const;
  void Finish(const Color& col, int size, int order, std::vector<Real> knots, std::vector<H> points);
  void Changed();  // refreshes the base class's samples
  Real Periodic(Real u) const;  // u modulo the domain for closed curves
  BSplineCore<kH> core_;
  bool closed_ = false;
  std::vector<Real> interpolation_params_;
};

}  // namespace curves

using NUBS2d = curves::BSpline<P2d, false>;
using NUBS3d = curves::BSpline<P3d, false>;
using NURBS2d = curves::BSpline<P2d, true>;
using NURBS3d = curves::BSpline<P3d, true>;

}  // namespace og
