#include "og/curves/bezier_curve.h"

#include <cmath>
#include <string>

#include "og/core/error.h"
#include "rational_derivative.h"

namespace og::curves {

namespace {

template <class Point, bool Rational>
std::string Name() {
  const bool plane = CurveSpace<Point>::kDim == 2;
  return std::string(Rational ? "RatBezierCurve" : "BezierCurve") + (plane ? "2d" : "3d");
}

}  // namespace

template <class Point, bool Rational>
typename Bezier<Point, Rational>::H Bezier<Point, Rational>::ToH(const Point& p, Real w) const {
  H h{};
  // A rational control point (x, w) becomes (w·x, w); with w = 0 it is (x, 0), the point at
  // infinity in the direction x (handbook, Figure 2.52).
  for (int c = 0; c < kDim; ++c) h[c] = Space::Get(p, c) * (Rational && w != 0 ? w : 1);
  if constexpr (Rational) h[kDim] = w;
  return h;
}

template <class Point, bool Rational>
Point Bezier<Point, Rational>::FromH(const H& h, bool control) const {
  Real c[kDim];
  const Real w = Rational ? h[kH - 1] : 1;
  // A control point of weight 0 is kept as its direction; a curve point of weight 0 is at
  // infinity (not finite, so drawing leaves a gap).
  for (int i = 0; i < kDim; ++i) c[i] = Rational && (w != 0 || !control) ? h[i] / w : h[i];
  return Space::Make(c);
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Def(const Color& col, int size, const std::vector<Point>& points,
                                  const std::vector<Real>& weights) {
  const std::string name = Name<Point, Rational>() + "::Def";
  if (points.size() < 2)
    throw Error(name + ": a Bézier curve needs at least 2 control points, got " + std::to_string(points.size()));
  if (weights.size() != points.size())
    throw Error(name + ": " + std::to_string(points.size()) + " control points need as many weights, got " +
                std::to_string(weights.size()));
  std::vector<H> b;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int c = 0; c < kDim; ++c)
      if (!std::isfinite(Space::Get(points[i], c)))
        throw Error(name + ": control point " + std::to_string(i) + " is not finite");
    if (!(weights[i] >= 0) || !std::isfinite(weights[i]))
      throw Error(name + ": weights must be finite and non-negative, but weight " + std::to_string(i) + " is " +
                  std::to_string(weights[i]));
    b.push_back(ToH(points[i], weights[i]));
  }
  core_.b = std::move(b);
  Changed();
  Space::Base::Def(col, size, 0, 1);
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Def(const Color& col, int size, const std::vector<Point>& points) {
  Def(col, size, points, std::vector<Real>(points.size(), 1));
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Def(const Color& col, int size, int pnum, const Point points[]) {
  if (pnum < 0) pnum = 0;
  Def(col, size, std::vector<Point>(points, points + pnum));
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Def(const Color& col, int size, int pnum, const Real coords[][kDim]) {
  std::vector<Point> points;
  for (int i = 0; i < pnum; ++i) points.push_back(Space::Make(coords[i]));
  Def(col, size, points);
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Def(const Color& col, int size, int pnum, const Point points[], const Real weights[]) {
  if (pnum < 0) pnum = 0;
  Def(col, size, std::vector<Point>(points, points + pnum), std::vector<Real>(weights, weights + pnum));
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Changed() {
  taylor_.clear();
  // ParamCurve2d is also an L2d of its first samples (the handbook's curve[ i ]): keep them true.
  if constexpr (kDim == 2)
    if (!this->points_.empty()) this->points_ = CurvePoints(this->u1, this->u2, static_cast<int>(this->points_.size()));
}

template <class Point, bool Rational>
Point Bezier<Point, Rational>::CurvePoint(Real u) {
  return FromH(core_.Point(u), false);
}

template <class Point, bool Rational>
typename Bezier<Point, Rational>::Vector Bezier<Point, Rational>::Derivative(Real u, int order) {
  if (order < 0) throw Error(Name<Point, Rational>() + "::Derivative: the order must be ≥ 0");
  if constexpr (!Rational) {
    const H d = core_.Derivative(u, order);
    return Space::MakeVector(d.data());
  } else {
    std::vector<H> a(static_cast<std::size_t>(order + 1));
    for (int j = 0; j <= order; ++j) a[j] = core_.Derivative(u, j);
    return Space::MakeVector(RationalDerivative<kH>(a.data(), order).data());
  }
}

template <class Point, bool Rational>
typename Bezier<Point, Rational>::Vector Bezier<Point, Rational>::FirstDerivative(Real u) {
  return Derivative(u, 1);
}

template <class Point, bool Rational>
typename Bezier<Point, Rational>::Vector Bezier<Point, Rational>::SecondDerivative(Real u) {
  return Derivative(u, 2);
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::CurvePoints(std::span<const Real> u, Point* out) const {
  if (core_.b.empty()) throw Error(Name<Point, Rational>() + ": the curve is not defined (call Def first)");
  if (taylor_.empty()) core_.TaylorCoefficients(taylor_, center_);
  // Point is kDim reals in a row (P2d, P3d), so the kernel writes into it directly.
  static_assert(sizeof(Point) == kDim * sizeof(Real));
  EvaluatePolynomial<kH, Rational>(taylor_.data(), core_.Degree(), center_, u.data(), static_cast<int>(u.size()),
                                   reinterpret_cast<Real*>(out));
}

template <class Point, bool Rational>
std::vector<Point> Bezier<Point, Rational>::CurvePoints(std::span<const Real> u) const {
  std::vector<Point> out(u.size());
  CurvePoints(u, out.data());
  return out;
}

template <class Point, bool Rational>
std::vector<Point> Bezier<Point, Rational>::CurvePoints(Real a, Real b, int n) const {
  if (n < 1) throw Error(Name<Point, Rational>() + "::CurvePoints: a grid needs at least one parameter");
  if (core_.b.empty()) throw Error(Name<Point, Rational>() + ": the curve is not defined (call Def first)");
  if (taylor_.empty()) core_.TaylorCoefficients(taylor_, center_);
  std::vector<Point> out(static_cast<std::size_t>(n));
  EvaluatePolynomialGrid<kH, Rational>(taylor_.data(), core_.Degree(), center_, a, n > 1 ? (b - a) / (n - 1) : 0, 0,
                                       n, reinterpret_cast<Real*>(out.data()));
  return out;
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Draw(ThinOrThick weight) const {
  if (core_.b.empty()) return;
  // A coarse pass tells how finely the one span must be sampled; both passes use the batch kernel.
  const int coarse_n = 33;
  const auto coarse = CurvePoints(0, 1, coarse_n);
  const int intervals = IntervalsFor(std::span<const Real>(reinterpret_cast<const Real*>(coarse.data()), coarse_n * kDim),
                                     kDim, DrawTolerance());
  const auto fine = CurvePoints(0, 1, std::max(intervals, this->Size() - 1) + 1);
  DrawChain(std::vector<P3d>(fine.begin(), fine.end()), this->color_, weight);
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::DrawControlPolygon(const Color& col, ThinOrThick weight) const {
  std::vector<P3d> points;
  for (int i = 0; i < GetPNum(); ++i) points.push_back(P3d(GetControlPoint(i)));
  DrawChain(points, col, weight);
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::MarkControlPoints(const Color& col, Real r1, Real r2) const {
  for (int i = 0; i < GetPNum(); ++i) GetControlPoint(i).Mark(col, r1, r2);
}

template <class Point, bool Rational>
std::vector<std::vector<Point>> Bezier<Point, Rational>::DeCasteljauPoints(Real u) const {
  std::vector<std::vector<Point>> levels;
  for (const auto& level : core_.Construction(u)) {
    std::vector<Point> points;
    for (const H& h : level) points.push_back(FromH(h, false));
    levels.push_back(std::move(points));
  }
  return levels;
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::DrawDeCasteljau(Real u, const Color& col, ThinOrThick weight, Real mark_radius) const {
  for (const auto& level : DeCasteljauPoints(u)) {
    DrawChain(std::vector<P3d>(level.begin(), level.end()), col, weight);
    if (mark_radius > 0)
      for (const Point& p : level) p.Mark(col, mark_radius, 0.6 * mark_radius);
  }
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Check(int i, const char* what) const {
  if (i < 0 || i >= GetPNum())
    throw Error(Name<Point, Rational>() + "::" + what + ": index " + std::to_string(i) + " is not in 0 … " +
                std::to_string(GetPNum() - 1));
}

template <class Point, bool Rational>
Point Bezier<Point, Rational>::GetControlPoint(int i) const {
  Check(i, "GetControlPoint");
  return FromH(core_.b[static_cast<std::size_t>(i)], true);
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::SetControlPoint(int i, const Point& p) {
  Check(i, "SetControlPoint");
  for (int c = 0; c < kDim; ++c)
    if (!std::isfinite(Space::Get(p, c)))
      throw Error(Name<Point, Rational>() + "::SetControlPoint: the point is not finite");
  core_.b[static_cast<std::size_t>(i)] = ToH(p, GetWeight(i));
  Changed();
}

template <class Point, bool Rational>
Real Bezier<Point, Rational>::GetWeight(int i) const {
  Check(i, "GetWeight");
  if constexpr (Rational) return core_.b[static_cast<std::size_t>(i)][kDim];
  return 1;
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::SetWeight(int i, Real w) {
  Check(i, "SetWeight");
  if constexpr (!Rational) {
    throw Error(Name<Point, Rational>() + "::SetWeight: an integral Bézier curve has no weights (use RatBezierCurve)");
  } else {
    if (!(w >= 0) || !std::isfinite(w))
      throw Error(Name<Point, Rational>() + "::SetWeight: weights must be finite and non-negative, got " +
                  std::to_string(w));
    const Point p = GetControlPoint(i);
    core_.b[static_cast<std::size_t>(i)] = ToH(p, w);
    Changed();
  }
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::Split(Real u, bool second_half) {
  if (!std::isfinite(u)) throw Error(Name<Point, Rational>() + "::Split: the parameter is not finite");
  core_.Split(u, second_half);
  Changed();
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::ElevateDegree(int times) {
  if (times < 0)
    throw Error(Name<Point, Rational>() + "::ElevateDegree: cannot lower the degree (got " + std::to_string(times) +
                ")");
  core_.ElevateDegree(times);
  Changed();
}

template <class Point, bool Rational>
void Bezier<Point, Rational>::ReverseOrder() {
  core_.Reverse();
  Changed();
}

template class Bezier<P2d, false>;
template class Bezier<P2d, true>;
template class Bezier<P3d, false>;
template class Bezier<P3d, true>;

}  // namespace og::curves
