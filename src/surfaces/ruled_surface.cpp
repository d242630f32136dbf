#include "og/surfaces/ruled_surface.h"

#include <cmath>
#include <limits>
#include <string>

#include "og/core/central_difference.h"
#include "og/core/error.h"
#include "og/core/function.h"
#include "og/core/ridders.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"

namespace og {

static Real Norm(const V3d& v) { return v.Length(); }

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

// d/du and d²/du² of a curve of vectors, extrapolated; Ridders where the estimate is poor.
template <class F>
void CurveDerivatives(F&& f, Real u, Real h, V3d& first, V3d& second) {
  const V3d centre = f(u);
  const auto r = CentralDifferencesAt<V3d>(f, u, h, centre, [](const V3d& v) { return v.Length(); });
  const Real eps = std::numeric_limits<Real>::epsilon(), size = centre.Length();
  first = r.first;
  second = r.second;
  if (!std::isfinite(r.first_error) || r.first_error * h > std::max(1e-6 * r.first.Length() * h, 1e3 * eps * (size + r.first.Length() * h)))
    first = RiddersLimit<V3d>([&](Real s) { return (f(u + s) - f(u - s)) / (2 * s); }, h);
  if (!std::isfinite(r.second_error) ||
      r.second_error * h * h > std::max(1e-5 * r.second.Length() * h * h, 1e4 * eps * (size + r.first.Length() * h)))
    second = RiddersLimit<V3d>([&](Real s) { return ((f(u + s) - centre) + (f(u - s) - centre)) / (s * s); }, 2 * h);
}

std::string At(Real u) { return "u = " + std::to_string(u); }

}  // namespace

void RuledSurface::Def(const Color& col, int n1, int n2, Real a1, Real a2, Real b1, Real b2) {
  ParamSurface::Def(col, n1, n2, a1, a2, b1, b2);
  for (int i = 0; i < n1; ++i) {
    const Real u = a1 + (a2 - a1) * i / (n1 - 1);
    const Real length = DirectionVector(u).Length();
    if (!(length > 0))
      throw Error(Name() + "::Def: the direction vector vanishes (or is not finite) at " + At(u) +
                  ": a ruled surface needs a generator at every u");
  }
}

void RuledSurface::DirectrixDerivatives(Real u, V3d& d1, V3d& d2) {
  CurveDerivatives([&](Real s) { return DirectrixPoint(s).ToVector(); }, u, 2e-3 * (u2 - u1), d1, d2);
}

void RuledSurface::DirectionDerivatives(Real u, V3d& e1, V3d& e2) {
  CurveDerivatives([&](Real s) { return DirectionVector(s); }, u, 2e-3 * (u2 - u1), e1, e2);
}

void RuledSurface::FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  V3d d1, d2, e1, e2;
  DirectrixDerivatives(u, d1, d2);
  DirectionDerivatives(u, e1, e2);
  su = d1 + v * e1;
  sv = DirectionVector(u);
}

void RuledSurface::SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) {
  V3d d1, d2, e1, e2;
  DirectrixDerivatives(u, d1, d2);
  DirectionDerivatives(u, e1, e2);
  suu = d2 + v * e2;
  suv = e1;
  svv = V3d(0, 0, 0);
}

RuledSurface::Unit RuledSurface::UnitGenerator(Real u, const char* method) {
  const SurfaceDerivatives at0 = Derivatives(u, 0, false);  // su = d' (placed), sv = e (placed)
  const V3d e = at0.sv;
  const Real length = e.Length();
  if (!(length > 0) || !std::isfinite(length))
    throw Error(Name() + "::" + method + ": the direction vector vanishes at " + At(u));
  const SurfaceDerivatives at1 = Derivatives(u, 1, false);
  const V3d e1 = at1.su - at0.su;  // e' = su(u, 1) − su(u, 0)
  Unit g;
  g.d = at0.point;
  g.d1 = at0.su;
  g.e = e / length;
  g.e1 = (e1 - (e1 * g.e) * g.e) / length;
  return g;
}

StrL3d RuledSurface::Generator(Real u) {
  const Unit g = UnitGenerator(u, "Generator");
  return StrL3d(g.d, g.e);
}

Real RuledSurface::CentralParameter(Real u) {
  const Unit g = UnitGenerator(u, "CentralParameter");
  const Real e1 = g.e1.SquaredLength();
  if (!(e1 > 1e-24 * g.d1.SquaredLength()))
    throw Error(Name() + "::CentralParameter: the generator at " + At(u) + " is parallel to its neighbours (no central point)");
  const Real w = -(g.d1 * g.e1) / e1;  // along the unit direction
  return w / Derivatives(u, 0, false).sv.Length();
}

P3d RuledSurface::CentralPoint(Real u) { return Point(u, CentralParameter(u)); }

Real RuledSurface::DistributionParameter(Real u) {
  const Unit g = UnitGenerator(u, "DistributionParameter");
  const Real e1 = g.e1.SquaredLength();
  if (!(e1 > 1e-24 * g.d1.SquaredLength()))
    throw Error(Name() + "::DistributionParameter: the generator at " + At(u) + " is parallel to its neighbours");
  return (g.d1 * (g.e ^ g.e1)) / e1;
}

std::vector<Real> RuledSurface::TorsalGenerators(int n) {
  if (n < 1) throw Error(Name() + "::TorsalGenerators: at least one interval is needed");
  // p = 0 where det( d', ê, ê' ) = 0; the determinant (not p) changes sign smoothly.
  auto det = [&](Real u) {
    const Unit g = UnitGenerator(u, "TorsalGenerators");
    return g.d1 * (g.e ^ g.e1);
  };
  std::vector<Real> zeros;
  Real a = u1, fa = det(a);
  for (int i = 1; i <= n; ++i) {
    const Real b = u1 + (u2 - u1) * i / n, fb = det(b);
    if (fa == 0) zeros.push_back(a);
    else if ((fa < 0) != (fb < 0) && fb != 0) zeros.push_back(FindZero(det, a, b));
    a = b;
    fa = fb;
  }
  if (fa == 0) zeros.push_back(a);
  return zeros;
}

bool RuledSurface::IsDevelopable(Real tolerance) {
  for (int i = 0; i <= 64; ++i) {
    const Real u = u1 + (u2 - u1) * (i + 0.5) / 65;
    const Unit g = UnitGenerator(u, "IsDevelopable");
    // |det( d', ê, ê' )| relative to |d'| |ê'|: zero for cylinders (ê' = 0) and torsal generators.
    if (std::fabs(g.d1 * (g.e ^ g.e1)) > tolerance * g.d1.Length() * std::max(g.e1.Length(), Real(1e-300)) +
                                             tolerance * tolerance)
      return false;
  }
  return true;
}

void RuledSurface::DrawStrictionCurve(const Color& col, ThinOrThick weight, Real offset) {
  StrictionCurve c;
  c.Def(col, *this, 4 * n1_);
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? 10 * DefaultOffset() : offset);
  std::vector<P3d> piece;
  auto flush = [&] {
    if (piece.size() >= 2) CurrentFrame().AddPolyline(piece, false, style);
    piece.clear();
  };
  const int n = 8 * n1_;
  for (int i = 0; i <= n; ++i) {
    const P3d p = c.CurvePoint(u1 + (u2 - u1) * i / n);
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) piece.push_back(p);
    else flush();
  }
  flush();
}

void RuledSurface::DrawGenerator(const Color& col, Real u, ThinOrThick weight, Real offset) {
  StraightLine3d(col, Point(u, v1), Point(u, v2), weight, offset < 0 ? 10 * DefaultOffset() : offset);
}

void StrictionCurve::Def(const Color& col, RuledSurface& surface, int n) {
  ParamCurve3d::Def(col, n, surface.u1, surface.u2);
  surface_ = &surface;
}

P3d StrictionCurve::CurvePoint(Real u) {
  if (!surface_) throw Error("StrictionCurve::CurvePoint: no surface (call Def first)");
  try {
    return surface_->CentralPoint(u);
  } catch (const Error&) {
    return P3d(kNaN, kNaN, kNaN);  // a cylindrical generator: a gap
  }
}

void NormalSurface::Def(const Color& col, ParamSurface& surface, std::function<P2d(Real)> uv, int n1, int n2, Real t1,
                        Real t2, Real w1, Real w2) {
  if (!uv) throw Error("NormalSurface::Def: the curve's parameter function is empty");
  base_ = &surface;
  uv_ = std::move(uv);
  RuledSurface::Def(col, n1, n2, t1, t2, w1, w2);
}

P3d NormalSurface::DirectrixPoint(Real t) {
  const P2d q = uv_(t);
  return base_->Point(q.x, q.y);
}

V3d NormalSurface::DirectionVector(Real t) {
  const P2d q = uv_(t);
  return base_->Normal(q.x, q.y);
}

}  // namespace og
