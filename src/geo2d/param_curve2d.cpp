#include "og/geo2d/param_curve2d.h"

#include <limits>
#include <string>

#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/core/gauss_legendre.h"
#include "og/core/ridders.h"
#include "og/draw/frame.h"

namespace og {

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

// World units per reference pixel of the view the frame is drawn in.
Real WorldPerReferencePixel() {
  const View& view = CurrentFrame().view;
  if (view.Is2d()) return (view.window.y2 - view.window.y1) / kReferenceHeight;
  return view.camera.eye.Distance(view.camera.target) / kReferenceHeight;
}

Real DistanceToChord(const P2d& p, const P2d& a, const P2d& b) {
  const V2d ab = b - a;
  const Real length = ab.Length();
  if (length == 0) return p.Distance(a);
  return std::fabs(Cross(ab, p - a)) / length;
}

}  // namespace

void ParamCurve2d::Def(const Color& col, int n, Real a, Real b) {
  if (n < 2) throw Error("ParamCurve2d::Def: at least 2 points are needed, got " + std::to_string(n));
  if (!(a < b)) throw Error("ParamCurve2d::Def: the parameter interval needs u1 < u2, got [" + std::to_string(a) +
                            ", " + std::to_string(b) + "]");
  color_ = col;
  u1 = a;
  u2 = b;
  points_.assign(static_cast<std::size_t>(n), P2d());
  Update();
}

void ParamCurve2d::Update() {
  const std::size_t n = points_.size();
  for (std::size_t i = 0; i < n; ++i) points_[i] = CurvePoint(u1 + (u2 - u1) * i / (n - 1));
}

// Small against the interval, so that the differences stay clear of singular points near by.
Real ParamCurve2d::Step() const { return 1e-3 * (u2 - u1 > 0 ? u2 - u1 : 1); }

V2d ParamCurve2d::FirstDerivative(Real u) {
  return RiddersLimit<V2d>([&](Real h) { return (CurvePoint(u + h) - CurvePoint(u - h)) / (2 * h); }, Step());
}

V2d ParamCurve2d::SecondDerivative(Real u) {
  const V2d p = CurvePoint(u).ToVector();
  return RiddersLimit<V2d>(
      [&](Real h) { return (CurvePoint(u + h).ToVector() - 2 * p + CurvePoint(u - h).ToVector()) / (h * h); },
      4 * Step());
}

V2d ParamCurve2d::NormalVector(Real u) { return Tangent(u).GetDir().Normal(); }

StrL2d ParamCurve2d::Tangent(Real u) { return StrL2d(CurvePoint(u), FirstDerivative(u)); }
StrL2d ParamCurve2d::Normal(Real u) { return StrL2d(CurvePoint(u), NormalVector(u)); }

Real ParamCurve2d::Curvature(Real u) {
  const V2d d1 = FirstDerivative(u), d2 = SecondDerivative(u);
  const Real speed = d1.Length();
  if (!(speed > 0)) throw Error("ParamCurve2d::Curvature: the curve is singular (zero velocity) at u = " + std::to_string(u));
  return Cross(d1, d2) / (speed * speed * speed);
}

Real ParamCurve2d::RadiusOfCurvature(Real u) {
  const Real k = std::fabs(Curvature(u));
  return k > 0 ? 1 / k : std::numeric_limits<Real>::infinity();
}

P2d ParamCurve2d::CurvatureCenter(Real u) {
  const Real k = Curvature(u);
  if (k == 0) return P2d(kNaN, kNaN);  // an inflection: the centre is at infinity
  return CurvePoint(u) + (1 / k) * FirstDerivative(u).Normal().Normalized();
}

Circ2d ParamCurve2d::OsculatingCircle(const Color& col, Real u) {
  Circ2d c;
  c.Def(col, CurvatureCenter(u), RadiusOfCurvature(u));
  return c;
}

Real ParamCurve2d::ArcLength(Real a, Real b, int accuracy) {
  return GaussLegendre5([&](Real u) { return FirstDerivative(u).Length(); }, a, b, accuracy);
}

// The envelope of lines X(u) + t·r(u): the point where (Y - X) × r has a vanishing derivative,
// t = (X' × r) / (r × r'), with X' and r' from the same extrapolated differences.
template <class PointF, class DirF>
P2d ParamCurve2d::Envelope(Real u, PointF point, DirF dir, Real* turn) {
  const P2d x = point(u);
  const V2d r = dir(u);
  const Real h = Step();
  const V2d dx = RiddersLimit<V2d>([&](Real s) { return (point(u + s) - point(u - s)) / (2 * s); }, h);
  const V2d dr = RiddersLimit<V2d>([&](Real s) { return (dir(u + s) - dir(u - s)) / (2 * s); }, h);
  const Real denominator = Cross(r, dr);
  if (turn) *turn = denominator;
  if (denominator == 0) return P2d(kNaN, kNaN);  // parallel neighbours: the envelope point is at infinity
  return x + (Cross(dx, r) / denominator) * r;
}

template <class F>
void ParamCurve2d::Sample(Real a, Real b, L2d& out, F f) {
  const int n = out.Size();
  if (n < 1) throw Error("ParamCurve2d: the L2d for the associated curve has no points; Def it with a size first");
  for (int i = 1; i <= n; ++i) out[i] = f(n == 1 ? a : a + (b - a) * (i - 1) / (n - 1));
}

template <class PointF, class DirF>
void ParamCurve2d::SampleEnvelope(Real a, Real b, L2d& out, PointF point, DirF dir) {
  const int n = out.Size();
  std::vector<Real> turn(static_cast<std::size_t>(std::max(n, 0)));
  int i = 0;
  Sample(a, b, out, [&](Real u) { return Envelope(u, point, dir, &turn[static_cast<std::size_t>(i++)]); });
  for (int k = 2; k <= n; ++k) {
    const Real t0 = turn[static_cast<std::size_t>(k - 2)], t1 = turn[static_cast<std::size_t>(k - 1)];
    if ((t0 > 0 && t1 < 0) || (t0 < 0 && t1 > 0)) {
      const P2d mid = 0.5 * (out[k - 1] + out[k]);
      P2d& farther = out[k - 1].Distance(mid) > out[k].Distance(mid) ? out[k - 1] : out[k];
      if (out[k - 1].Distance(out[k]) > 0) farther = P2d(kNaN, kNaN);
    }
  }
}

void ParamCurve2d::GetEvolute(Real a, Real b, L2d& evolute) {
  Sample(a, b, evolute, [&](Real u) { return CurvatureCenter(u); });
}

namespace {
// The direction of a ray after reflection on a line with direction t.
V2d Reflected(const V2d& ray, const V2d& t) {
  const V2d e = t.Normalized();
  return 2 * (ray * e) * e - ray;
}
}  // namespace

void ParamCurve2d::GetCata(const P2d& pole, Real a, Real b, L2d& catacaustic) {
  auto point = [&](Real u) { return CurvePoint(u); };
  auto dir = [&](Real u) { return Reflected((pole - CurvePoint(u)).Normalized(), FirstDerivative(u)); };
  SampleEnvelope(a, b, catacaustic, point, dir);
}

void ParamCurve2d::GetCata(const V2d& light, Real a, Real b, L2d& catacaustic) {
  const V2d incoming = -light.Normalized();  // from the curve point back toward the light
  auto point = [&](Real u) { return CurvePoint(u); };
  auto dir = [&](Real u) { return Reflected(incoming, FirstDerivative(u)); };
  SampleEnvelope(a, b, catacaustic, point, dir);
}

void ParamCurve2d::GetPedal(const P2d& pole, Real a, Real b, L2d& pedal) {
  Sample(a, b, pedal, [&](Real u) { return Tangent(u).NormalProjectionOfPoint(pole); });
}

void ParamCurve2d::GetOrtho(const P2d& pole, Real a, Real b, L2d& orthonomic) {
  Sample(a, b, orthonomic, [&](Real u) {
    P2d p = pole;
    return p.Reflect(Tangent(u));
  });
}

void ParamCurve2d::GetAntiPedal(const P2d& pole, Real a, Real b, L2d& antipedal) {
  // The curve whose pedal is this one: envelope of the lines through c(u) perpendicular to c(u) − pole.
  auto point = [&](Real u) { return CurvePoint(u); };
  auto dir = [&](Real u) { return (CurvePoint(u) - pole).Normal(); };
  SampleEnvelope(a, b, antipedal, point, dir);
}

void ParamCurve2d::GetAntiOrtho(const P2d& pole, Real a, Real b, L2d& antiorthonomic) {
  // The curve whose orthonomic is this one: envelope of the perpendicular bisectors of pole and c(u).
  auto point = [&](Real u) { return 0.5 * (pole + CurvePoint(u)); };
  auto dir = [&](Real u) { return (CurvePoint(u) - pole).Normal(); };
  SampleEnvelope(a, b, antiorthonomic, point, dir);
}

void ParamCurve2d::GetInvolute(Real param_value, Real a, Real b, L2d& involute) {
  // Unwinding a thread fixed at param_value: the point lies on the tangent, as far from the curve
  // point as the arc back to param_value. Arc lengths are accumulated from sample to sample.
  Real previous_u = param_value, length = 0;
  Sample(a, b, involute, [&](Real u) {
    length += ArcLength(previous_u, u, previous_u == param_value ? 60 : 2);
    previous_u = u;
    return CurvePoint(u) - length * FirstDerivative(u).Normalized();
  });
}

void ParamCurve2d::GetOffset(Real distance, Real a, Real b, L2d& offset) {
  Sample(a, b, offset, [&](Real u) { return CurvePoint(u) + distance * NormalVector(u); });
}

std::vector<P2d> ParamCurve2d::Refined() const {
  // CurvePoint is non-const in the handbook's API; evaluating it does not change the curve.
  auto& self = const_cast<ParamCurve2d&>(*this);
  const Real tolerance = 0.1 * WorldPerReferencePixel();
  const std::size_t n = std::max<std::size_t>(points_.size(), 2);
  std::vector<P2d> out;
  out.reserve(n * 2);
  const P2d gap(kNaN, kNaN);
  auto push = [&](const P2d& p) {
    if (!out.empty() && Finite(out.back()) && Finite(p) && max_dist_ > 0 && out.back().Distance(p) > max_dist_)
      out.push_back(gap);
    out.push_back(Finite(p) ? p : gap);
  };
  // Bisects [a, b] until the middle point lies within the tolerance of the chord.
  auto refine = [&](auto&& self_ref, Real a, const P2d& pa, Real b, const P2d& pb, int depth) -> void {
    const Real m = 0.5 * (a + b);
    const P2d pm = self.CurvePoint(m);
    const bool finite_ends = Finite(pa) && Finite(pb);
    const bool smooth = finite_ends && Finite(pm) && DistanceToChord(pm, pa, pb) <= tolerance;
    const bool hopeless = !Finite(pa) && !Finite(pb) && !Finite(pm);
    if (depth < 14 && !smooth && !hopeless) {
      self_ref(self_ref, a, pa, m, pm, depth + 1);
      self_ref(self_ref, m, pm, b, pb, depth + 1);
      return;
    }
    push(pb);
  };
  P2d previous = self.CurvePoint(u1);
  push(previous);
  for (std::size_t i = 1; i < n; ++i) {
    const Real a = u1 + (u2 - u1) * (i - 1) / (n - 1), b = u1 + (u2 - u1) * i / (n - 1);
    const P2d next = self.CurvePoint(b);
    refine(refine, a, previous, b, next, 0);
    previous = next;
  }
  return out;
}

void ParamCurve2d::Draw(ThinOrThick weight) const {
  L2d chain;
  chain.Def(color_, Refined());
  chain.Draw(weight);
}

void ParamCurve2d::Draw(ThinOrThick weight, Real max_dist) {
  max_dist_ = max_dist;
  Draw(weight);
  max_dist_ = -1;
}

}  // namespace og
