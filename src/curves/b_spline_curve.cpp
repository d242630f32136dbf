#include "og/curves/b_spline_curve.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "og/core/error.h"
#include "rational_derivative.h"

namespace og::curves {

namespace {

template <class Point, bool Rational>
std::string Name() {
  const bool plane = CurveSpace<Point>::kDim == 2;
  return std::string(Rational ? "NURBS" : "NUBS") + (plane ? "2d" : "3d");
}

}  // namespace

template <class Point, bool Rational>
typename BSpline<Point, Rational>::H BSpline<Point, Rational>::ToH(const Point& p, Real w) const {
  H h{};
  for (int c = 0; c < kDim; ++c) h[c] = Space::Get(p, c) * (Rational && w != 0 ? w : 1);
  if constexpr (Rational) h[kDim] = w;
  return h;
}

template <class Point, bool Rational>
Point BSpline<Point, Rational>::FromH(const H& h, bool control) const {
  Real c[kDim];
  const Real w = Rational ? h[kH - 1] : 1;
  // A control point of weight 0 is kept as its direction; a curve point of weight 0 is at
  // infinity (not finite, so drawing leaves a gap).
  for (int i = 0; i < kDim; ++i) c[i] = Rational && (w != 0 || !control) ? h[i] / w : h[i];
  return Space::Make(c);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Finish(const Color& col, int size, int order, std::vector<Real> knots,
                                      std::vector<H> points) {
  core_.Def(Name<Point, Rational>() + "::Def", order, std::move(knots), std::move(points));
  Space::Base::Def(col, size, core_.Lo(), core_.Hi());
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Def(const Color& col, int size, int order, const std::vector<Real>& knots,
                                   const std::vector<Point>& points, const std::vector<Real>& weights) {
  const std::string name = Name<Point, Rational>() + "::Def";
  if (!weights.empty() && weights.size() != points.size())
    throw Error(name + ": " + std::to_string(points.size()) + " control points need as many weights, got " +
                std::to_string(weights.size()));
  if (!Rational && !weights.empty())
    for (Real w : weights)
      if (w != 1) throw Error(name + ": a NUBS has no weights (use NURBS for weights other than 1)");
  std::vector<H> h;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Real w = weights.empty() ? 1 : weights[i];
    if (!(w >= 0) || !std::isfinite(w))
      throw Error(name + ": weights must be finite and non-negative, but weight " + std::to_string(i) + " is " +
                  std::to_string(w));
    h.push_back(ToH(points[i], w));
  }
  closed_ = false;
  interpolation_params_.clear();
  Finish(col, size, order, knots, std::move(h));
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Def(const Color& col, int size, int knum, const Real knots[], int pnum,
                                   const Point points[], const Real weights[]) {
  const std::string name = Name<Point, Rational>() + "::Def";
  if (pnum < 1) throw Error(name + ": no control points given");
  if (knum <= pnum)
    throw Error(name + ": " + std::to_string(pnum) + " control points need more knots than points (order = knots − points), got " +
                std::to_string(knum) + " knots");
  const int order = knum - pnum;
  std::vector<Real> w;
  if (weights) w.assign(weights, weights + pnum);
  Def(col, size, order, std::vector<Real>(knots, knots + knum), std::vector<Point>(points, points + pnum), w);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Def(const Color& col, int size, int knum, const Real knots[], int pnum,
                                   const Point points[]) {
  Def(col, size, knum, knots, pnum, points, nullptr);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Def(const Color& col, int size, int pnum, const Point points[], const Real weights[],
                                   int continuity, bool closed) {
  const std::string name = Name<Point, Rational>() + "::Def";
  if (continuity < 0) throw Error(name + ": the continuity class must be ≥ 0, got " + std::to_string(continuity));
  if (pnum < 2) throw Error(name + ": a B-spline needs at least 2 control points, got " + std::to_string(pnum));
  // The handbook's listing of NUBS2d::Def: closed curves repeat the first continuity + 1 points
  // over uniform knots 0, 1, 2, …; open ones take k-fold knots 0 and n − k + 2 at the ends.
  const int N = closed ? pnum + continuity + 1 : pnum;
  const int k = std::min(continuity + 2, N), n = N - 1, M = k + N;
  std::vector<Point> p(static_cast<std::size_t>(N));
  std::vector<Real> w(static_cast<std::size_t>(N), 1);
  for (int i = 0; i < N; ++i) {
    p[i] = points[i % pnum];
    if (weights) w[i] = weights[i % pnum];
  }
  std::vector<Real> t(static_cast<std::size_t>(M));
  if (closed) {
    for (int i = 0; i < M; ++i) t[i] = i;
  } else {
    for (int i = 0; i < k; ++i) t[i] = 0;
    for (int i = n + 1; i < M; ++i) t[i] = n - k + 2;
    for (int i = k; i <= n; ++i) t[i] = i - k + 1;
  }
  Def(col, size, k, t, p, w);
  closed_ = closed;
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Def(const Color& col, int size, int pnum, const Point points[], int continuity,
                                   bool closed) {
  Def(col, size, pnum, points, nullptr, continuity, closed);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::DefInterpolating(const Color& col, int size, int pnum, const Point points[],
                                                int continuity) {
  const std::string name = Name<Point, Rational>() + "::DefInterpolating";
  if (continuity < 0) throw Error(name + ": the continuity class must be ≥ 0, got " + std::to_string(continuity));
  if (pnum < 2) throw Error(name + ": interpolation needs at least 2 points, got " + std::to_string(pnum));
  const int order = std::min(continuity + 2, pnum);
  std::vector<HPoint<kDim>> q(static_cast<std::size_t>(pnum));
  for (int i = 0; i < pnum; ++i)
    for (int c = 0; c < kDim; ++c) {
      q[i][c] = Space::Get(points[i], c);
      if (!std::isfinite(q[i][c])) throw Error(name + ": point " + std::to_string(i) + " is not finite");
    }
  auto params = ChordLengthParameters<kDim>(q);
  for (int i = 1; i < pnum; ++i)
    if (!(params[i] > params[i - 1]))
      throw Error(name + ": points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                  " coincide; interpolation needs distinct neighbours");
  auto knots = AveragedKnots(params, order);
  const auto d = InterpolationPoints<kDim>(name, q, params, knots, order);
  std::vector<Point> p;
  for (const auto& x : d) p.push_back(Space::Make(x.data()));
  Def(col, size, order, knots, p);
  interpolation_params_ = std::move(params);
}

template <class Point, bool Rational>
Real BSpline<Point, Rational>::GetInterpolationParameter(int i) const {
  Check(i, static_cast<int>(interpolation_params_.size()), "GetInterpolationParameter");
  return interpolation_params_[static_cast<std::size_t>(i)];
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::CheckDefined(const char* what) const {
  if (core_.PointNum() == 0) throw Error(Name<Point, Rational>() + "::" + what + ": the curve is not defined (call Def first)");
}

template <class Point, bool Rational>
Point BSpline<Point, Rational>::CurvePoint(Real u) {
  CheckDefined("CurvePoint");
  return FromH(core_.DeBoor(Periodic(u)), false);
}

template <class Point, bool Rational>
Real BSpline<Point, Rational>::Periodic(Real u) const {
  // A closed curve is periodic: any parameter is taken modulo the domain.
  if (!closed_ || !std::isfinite(u) || (u >= this->u1 && u <= this->u2)) return u;
  const Real period = this->u2 - this->u1;
  Real r = std::fmod(u - this->u1, period);
  if (r < 0) r += period;
  return this->u1 + r;
}

template <class Point, bool Rational>
typename BSpline<Point, Rational>::Vector BSpline<Point, Rational>::Derivative(Real u, int order) {
  CheckDefined("Derivative");
  if (order < 0) throw Error(Name<Point, Rational>() + "::Derivative: the order must be ≥ 0");
  std::array<H, 8> small;
  std::vector<H> big;
  H* a = small.data();
  if (order >= static_cast<int>(small.size())) {
    big.resize(static_cast<std::size_t>(order + 1));
    a = big.data();
  }
  core_.Derivatives(Periodic(u), order, a);
  if constexpr (Rational) return Space::MakeVector(RationalDerivative<kH>(a, order).data());
  return Space::MakeVector(a[order].data());
}

template <class Point, bool Rational>
typename BSpline<Point, Rational>::Vector BSpline<Point, Rational>::FirstDerivative(Real u) {
  return Derivative(u, 1);
}

template <class Point, bool Rational>
typename BSpline<Point, Rational>::Vector BSpline<Point, Rational>::SecondDerivative(Real u) {
  return Derivative(u, 2);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::CurvePoints(std::span<const Real> u, Point* out) const {
  CheckDefined("CurvePoints");
  static_assert(sizeof(Point) == kDim * sizeof(Real));  // the kernel writes the coordinates in place
  core_.Evaluate(u, Rational, reinterpret_cast<Real*>(out));
}

template <class Point, bool Rational>
std::vector<Point> BSpline<Point, Rational>::CurvePoints(std::span<const Real> u) const {
  std::vector<Point> out(u.size());
  CurvePoints(u, out.data());
  return out;
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::CurvePoints(Real a, Real b, int n, Point* out) const {
  CheckDefined("CurvePoints");
  core_.EvaluateGrid(a, b, n, Rational, reinterpret_cast<Real*>(out));
}

template <class Point, bool Rational>
std::vector<Point> BSpline<Point, Rational>::CurvePoints(Real a, Real b, int n) const {
  std::vector<Point> out(static_cast<std::size_t>(std::max(n, 0)));
  CurvePoints(a, b, n, out.data());
  return out;
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::FirstDerivatives(std::span<const Real> u, Vector* out) const {
  CheckDefined("FirstDerivatives");
  static_assert(sizeof(Vector) == kDim * sizeof(Real));
  core_.EvaluateDerivative(u, Rational, reinterpret_cast<Real*>(out));
}

template <class Point, bool Rational>
std::vector<typename BSpline<Point, Rational>::Vector> BSpline<Point, Rational>::FirstDerivatives(
    std::span<const Real> u) const {
  std::vector<Vector> out(u.size());
  FirstDerivatives(u, out.data());
  return out;
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Draw(ThinOrThick weight) const {
  if (core_.PointNum() == 0) return;
  // Span by span: a coarse batch pass says how many intervals the chords need there, then one
  // sorted parameter array for the whole curve goes through the batch kernel.
  const Real tolerance = DrawTolerance();
  const auto& t = core_.Knots();
  const int n = core_.PointNum() - 1;
  const int coarse_n = 17;
  std::vector<Real> params;
  std::vector<Point> coarse(coarse_n);
  const int minimum = std::max(1, (this->Size() - 1) / std::max(1, n - core_.Order() + 2));
  for (int r = core_.Order() - 1; r <= n; ++r) {
    const Real a = t[r], b = t[r + 1];
    if (!(a < b)) continue;
    CurvePoints(a, b, coarse_n, coarse.data());
    const int m = std::max(minimum, IntervalsFor(std::span<const Real>(reinterpret_cast<const Real*>(coarse.data()),
                                                                     coarse_n * kDim),
                                               kDim, tolerance));
    for (int i = 0; i < m; ++i) params.push_back(a + (b - a) * i / m);
  }
  params.push_back(core_.Hi());
  const auto points = CurvePoints(params);
  DrawChain(std::vector<P3d>(points.begin(), points.end()), this->color_, weight);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::DrawControlPolygon(const Color& col, ThinOrThick weight) const {
  std::vector<P3d> points;
  for (int i = 0; i < GetPointNum(); ++i) points.push_back(P3d(GetControlPoint(i)));
  DrawChain(points, col, weight);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::MarkControlPoints(const Color& col, Real r1, Real r2) const {
  for (int i = 0; i < GetPointNum(); ++i) GetControlPoint(i).Mark(col, r1, r2);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Check(int i, int size, const char* what) const {
  if (i < 0 || i >= size)
    throw Error(Name<Point, Rational>() + "::" + what + ": index " + std::to_string(i) + " is not in 0 … " +
                std::to_string(size - 1));
}

template <class Point, bool Rational>
Real BSpline<Point, Rational>::GetKnot(int i) const {
  Check(i, GetKnotNum(), "GetKnot");
  return core_.Knot(i);
}

template <class Point, bool Rational>
Point BSpline<Point, Rational>::GetControlPoint(int i) const {
  Check(i, GetPointNum(), "GetControlPoint");
  return FromH(core_.Point(i), true);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::SetControlPoint(int i, const Point& p) {
  Check(i, GetPointNum(), "SetControlPoint");
  for (int c = 0; c < kDim; ++c)
    if (!std::isfinite(Space::Get(p, c)))
      throw Error(Name<Point, Rational>() + "::SetControlPoint: the point is not finite");
  core_.SetPoint(i, ToH(p, GetWeight(i)));
  Changed();
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::Changed() {
  // ParamCurve2d is also an L2d of its first samples (the handbook's curve[ i ]): keep them true.
  if constexpr (kDim == 2)
    if (!this->points_.empty()) this->points_ = CurvePoints(this->u1, this->u2, static_cast<int>(this->points_.size()));
}

template <class Point, bool Rational>
Real BSpline<Point, Rational>::GetWeight(int i) const {
  Check(i, GetPointNum(), "GetWeight");
  if constexpr (Rational) return core_.Point(i)[kDim];
  return 1;
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::SetWeight(int i, Real w) {
  Check(i, GetPointNum(), "SetWeight");
  if constexpr (!Rational) {
    throw Error(Name<Point, Rational>() + "::SetWeight: a NUBS has no weights (use NURBS)");
  } else {
    if (!(w >= 0) || !std::isfinite(w))
      throw Error(Name<Point, Rational>() + "::SetWeight: weights must be finite and non-negative, got " +
                  std::to_string(w));
    core_.SetPoint(i, ToH(GetControlPoint(i), w));
    Changed();
  }
}

template <class Point, bool Rational>
Real BSpline<Point, Rational>::BaseFunction(int i, Real u) const {
  Check(i, GetPointNum(), "BaseFunction");
  return core_.Basis(i, core_.Order(), u);
}

template <class Point, bool Rational>
void BSpline<Point, Rational>::InsertKnot(Real u) {
  CheckDefined("InsertKnot");
  core_.InsertKnot(u);
  this->u1 = core_.Lo();
  this->u2 = core_.Hi();
  Changed();
}

template class BSpline<P2d, false>;
template class BSpline<P2d, true>;
template class BSpline<P3d, false>;
template class BSpline<P3d, true>;

}  // namespace og::curves
