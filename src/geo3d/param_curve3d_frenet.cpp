// The moving frame, curvature derivatives, osculating circle and sphere of ParamCurve3d.
#include <cmath>
#include <string>

#include "og/core/error.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/param_curve3d.h"
#include "og/geo3d/poly3d.h"

namespace og {

void ParamCurve3d::FrenetFrame(Real u, V3d& tangent, V3d& normal, V3d& binormal) {
  const V3d d1 = FirstDerivative(u), d2 = SecondDerivative(u);
  const V3d b = d1 ^ d2;
  if (!(b.Length() > 0) || !(d1.Length() > 0))
    throw Error("ParamCurve3d::FrenetFrame: the curve has no osculating plane at u = " + std::to_string(u) +
                " (an inflection or a singular point)");
  tangent = d1.Normalized();
  binormal = b.Normalized();
  normal = binormal ^ tangent;
}

Real ParamCurve3d::RadiusOfCurvature(Real u) {
  const Real k = Curvature(u);
  if (!(k > 0)) throw Error("ParamCurve3d::RadiusOfCurvature: the curvature vanishes at u = " + std::to_string(u));
  return 1 / k;
}

Real ParamCurve3d::RadiusOfCurvatureChange(Real u) {
  // κ = |r' × r''| / |r'|³; with c = r' × r'' (so c' = r' × r''') and v = |r'|:
  // dκ/du = (c · c') / (|c| v³) − 3 |c| (r' · r'') / v⁵, and dρ/ds = −(dκ/du) / (κ² v).
  const V3d d1 = FirstDerivative(u), d2 = SecondDerivative(u), d3 = ThirdDerivative(u);
  const V3d c = d1 ^ d2, dc = d1 ^ d3;
  const Real v = d1.Length(), cl = c.Length();
  if (!(v > 0)) throw Error("ParamCurve3d::RadiusOfCurvatureChange: the curve is singular (zero velocity) at u = " + std::to_string(u));
  if (!(cl > 0)) throw Error("ParamCurve3d::RadiusOfCurvatureChange: the curvature vanishes at u = " + std::to_string(u));
  const Real dk = (c * dc) / (cl * v * v * v) - 3 * cl * (d1 * d2) / (v * v * v * v * v);
  const Real k = cl / (v * v * v);
  return -dk / (k * k * v);
}

V3d ParamCurve3d::DarbouxVector(Real u) {
  V3d t, n, b;
  FrenetFrame(u, t, n, b);
  return Torsion(u) * t + Curvature(u) * b;
}

Plane ParamCurve3d::NormalPlane(Real u) { return Plane(CurvePoint(u), FirstDerivative(u)); }

Plane ParamCurve3d::RectifyingPlane(Real u) { return Plane(CurvePoint(u), PrincipalNormal(u)); }

StrL3d ParamCurve3d::PolarAxis(Real u) { return StrL3d(CurvatureCenter(u), Binormal(u)); }

Circ3d ParamCurve3d::OsculatingCircle(const Color& col, Real u, int n) {
  const P3d center = CurvatureCenter(u);
  if (!std::isfinite(center.x + center.y + center.z))
    throw Error("ParamCurve3d::OsculatingCircle: the curvature vanishes at u = " + std::to_string(u));
  Circ3d circle;
  circle.Def(col, CurvePoint(u), StrL3d(center, Binormal(u)), n);
  return circle;
}

P3d ParamCurve3d::OsculatingSphereCenter(Real u) {
  V3d t, n, b;
  FrenetFrame(u, t, n, b);
  const Real tau = Torsion(u);
  if (!(std::fabs(tau) > 1e-12 * Curvature(u)))
    throw Error("ParamCurve3d::OsculatingSphereCenter: the torsion vanishes at u = " + std::to_string(u) +
                ", the osculating sphere degenerates to the osculating plane");
  return CurvePoint(u) + RadiusOfCurvature(u) * n + (RadiusOfCurvatureChange(u) / tau) * b;
}

Real ParamCurve3d::OsculatingSphereRadius(Real u) {
  const Real tau = Torsion(u);
  if (!(std::fabs(tau) > 1e-12 * Curvature(u)))
    throw Error("ParamCurve3d::OsculatingSphereRadius: the torsion vanishes at u = " + std::to_string(u) +
                ", the osculating sphere degenerates to the osculating plane");
  const Real rho = RadiusOfCurvature(u), q = RadiusOfCurvatureChange(u) / tau;
  return std::sqrt(rho * rho + q * q);
}

namespace {

// A line with a small arrow head of two strokes in the plane of the line and `side`.
void Arrow(const Color& col, const P3d& from, const V3d& dir, const V3d& side, Real length, ThinOrThick weight) {
  const P3d tip = from + length * dir;
  StraightLine3d(col, from, tip, weight, 10 * DefaultOffset());
  const Real head = 0.18 * length;
  StraightLine3d(col, tip, tip - head * dir + 0.4 * head * side, weight, 10 * DefaultOffset());
  StraightLine3d(col, tip, tip - head * dir - 0.4 * head * side, weight, 10 * DefaultOffset());
}

}  // namespace

void ParamCurve3d::DrawFrenetFrame(Real u, Real length, ThinOrThick weight) {
  V3d t, n, b;
  FrenetFrame(u, t, n, b);
  const P3d p = CurvePoint(u);
  Arrow(Red, p, t, n, length, weight);
  Arrow(Green, p, n, b, length, weight);
  Arrow(Blue, p, b, t, length, weight);
}

}  // namespace og
