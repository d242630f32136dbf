#include "og/geo3d/param_curve3d.h"

#include <cmath>
#include <limits>
#include <string>

#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/core/gauss_legendre.h"
#include "og/core/ridders.h"
#include "og/draw/frame.h"

namespace og {

// The norm Ridders' extrapolation measures its error in (V2d has one in core).
static Real Norm(const V3d& v) { return v.Length(); }

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

Real WorldPerReferencePixel() {
  const View& view = CurrentFrame().view;
  if (view.Is2d()) return (view.window.y2 - view.window.y1) / kReferenceHeight;
  return 2 * view.camera.HalfHeightAtTarget() / kReferenceHeight;
}

Real DistanceToChord(const P3d& p, const P3d& a, const P3d& b) {
  const V3d ab = b - a;
  const Real length = ab.Length();
  if (length == 0) return p.Distance(a);
  return ((p - a) ^ ab).Length() / length;
}

}  // namespace

void ParamCurve3d::Def(const Color& col, int n, Real a, Real b) {
  if (n < 2) throw Error("ParamCurve3d::Def: at least 2 points are needed, got " + std::to_string(n));
  if (!(a < b))
    throw Error("ParamCurve3d::Def: the parameter interval needs u1 < u2, got [" + std::to_string(a) + ", " +
                std::to_string(b) + "]");
  color_ = col;
  n_ = n;
  u1 = a;
  u2 = b;
}

V3d ParamCurve3d::FirstDerivative(Real u) {
  return RiddersLimit<V3d>([&](Real h) { return (CurvePoint(u + h) - CurvePoint(u - h)) / (2 * h); }, Step());
}

V3d ParamCurve3d::SecondDerivative(Real u) {
  const V3d p = CurvePoint(u).ToVector();
  return RiddersLimit<V3d>(
      [&](Real h) { return (CurvePoint(u + h).ToVector() - 2 * p + CurvePoint(u - h).ToVector()) / (h * h); },
      4 * Step());
}

V3d ParamCurve3d::ThirdDerivative(Real u) {
  return RiddersLimit<V3d>([&](Real h) { return (SecondDerivative(u + h) - SecondDerivative(u - h)) / (2 * h); },
                           4 * Step());
}

StrL3d ParamCurve3d::Tangent(Real u) { return StrL3d(CurvePoint(u), FirstDerivative(u)); }

V3d ParamCurve3d::Binormal(Real u) {
  const V3d b = FirstDerivative(u) ^ SecondDerivative(u);
  if (!(b.Length() > 0))
    throw Error("ParamCurve3d::Binormal: the curve has no osculating plane at u = " + std::to_string(u) +
                " (an inflection or a singular point)");
  return b.Normalized();
}

V3d ParamCurve3d::PrincipalNormal(Real u) { return (Binormal(u) ^ FirstDerivative(u)).Normalized(); }

Plane ParamCurve3d::OsculatingPlane(Real u) { return Plane(CurvePoint(u), Binormal(u)); }

Real ParamCurve3d::Curvature(Real u) {
  const V3d d1 = FirstDerivative(u), d2 = SecondDerivative(u);
  const Real speed = d1.Length();
  if (!(speed > 0))
    throw Error("ParamCurve3d::Curvature: the curve is singular (zero velocity) at u = " + std::to_string(u));
  return (d1 ^ d2).Length() / (speed * speed * speed);
}

Real ParamCurve3d::Torsion(Real u) {
  const V3d d1 = FirstDerivative(u), d2 = SecondDerivative(u), d3 = ThirdDerivative(u);
  const V3d b = d1 ^ d2;
  const Real b2 = b.SquaredLength();
  if (!(b2 > 0)) throw Error("ParamCurve3d::Torsion: the curvature vanishes at u = " + std::to_string(u));
  return (b * d3) / b2;
}

P3d ParamCurve3d::CurvatureCenter(Real u) {
  const Real k = Curvature(u);
  if (k == 0) return P3d(kNaN, kNaN, kNaN);
  return CurvePoint(u) + (1 / k) * PrincipalNormal(u);
}

Real ParamCurve3d::ArcLength(Real a, Real b, int accuracy) {
  return GaussLegendre5([&](Real u) { return FirstDerivative(u).Length(); }, a, b, accuracy);
}

std::vector<P3d> ParamCurve3d::Refined() const {
  // CurvePoint is non-const in the handbook's API; evaluating it does not change the curve.
  auto& self = const_cast<ParamCurve3d&>(*this);
  const Real tolerance = 0.1 * WorldPerReferencePixel();
  const int n = std::max(n_, 2);
  std::vector<P3d> out;
  const P3d gap(kNaN, kNaN, kNaN);
  auto refine = [&](auto&& again, Real a, const P3d& pa, Real b, const P3d& pb, int depth) -> void {
    const Real m = 0.5 * (a + b);
    const P3d pm = self.CurvePoint(m);
    const bool smooth = Finite(pa) && Finite(pb) && Finite(pm) && DistanceToChord(pm, pa, pb) <= tolerance;
    const bool hopeless = !Finite(pa) && !Finite(pb) && !Finite(pm);
    if (depth < 14 && !smooth && !hopeless) {
      again(again, a, pa, m, pm, depth + 1);
      again(again, m, pm, b, pb, depth + 1);
      return;
    }
    out.push_back(Finite(pb) ? pb : gap);
  };
  P3d previous = self.CurvePoint(u1);
  out.push_back(Finite(previous) ? previous : gap);
  for (int i = 1; i < n; ++i) {
    const Real a = u1 + (u2 - u1) * (i - 1) / (n - 1), b = u1 + (u2 - u1) * i / (n - 1);
    const P3d next = self.CurvePoint(b);
    refine(refine, a, previous, b, next, 0);
    previous = next;
  }
  return out;
}

void ParamCurve3d::Draw(ThinOrThick weight) const { Draw(color_, weight); }

void ParamCurve3d::Draw(const Color& col, ThinOrThick weight) const {
  // Non-finite points split the chain into separate polylines.
  std::vector<P3d> piece;
  auto flush = [&] {
    if (piece.size() >= 2) CurrentFrame().AddPolyline(piece, false, Style{col, static_cast<float>(weight)});
    piece.clear();
  };
  for (const P3d& p : Refined()) {
    if (Finite(p)) piece.push_back(p);
    else flush();
  }
  flush();
}

}  // namespace og
