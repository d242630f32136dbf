#include "og/surfaces/quadric.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "og/core/error.h"
#include "og/core/function.h"

namespace og {

namespace {

void RequirePositive(const char* who, std::initializer_list<Real> values) {
  for (const Real x : values)
    if (!(x > 0) || !std::isfinite(x)) throw Error(std::string(who) + ": the semi-axes and the size must be positive");
}

Real Angle(Real y, Real x) {
  const Real a = std::atan2(y, x);
  return a < 0 ? a + 2 * PI : a;
}

}  // namespace

void Ellipsoid::Def(const Color& col, Real a, Real b, Real c, int n1, int n2) {
  RequirePositive("Ellipsoid::Def", {a, b, c});
  a_ = a, b_ = b, c_ = c;
  ParamSurface::Def(col, n1, n2, -PI_2, PI_2, 0, 2 * PI);
}

P3d Ellipsoid::SurfacePoint(Real u, Real v) {
  return P3d(a_ * std::cos(u) * std::cos(v), b_ * std::cos(u) * std::sin(v), c_ * std::sin(u));
}

P2d Ellipsoid::ParametersOf(const P3d& p) const {
  return P2d(std::asin(std::clamp(p.z / c_, Real(-1), Real(1))), Angle(p.y / b_, p.x / a_));
}

void HyperboloidOfOneSheet::Def(const Color& col, Real a, Real b, Real c, Real h, int n1, int n2) {
  RequirePositive("HyperboloidOfOneSheet::Def", {a, b, c, h});
  a_ = a, b_ = b, c_ = c;
  ParamSurface::Def(col, n1, n2, -h, h, 0, 2 * PI);
}

P3d HyperboloidOfOneSheet::SurfacePoint(Real u, Real v) {
  return P3d(a_ * std::cosh(u) * std::cos(v), b_ * std::cosh(u) * std::sin(v), c_ * std::sinh(u));
}

P2d HyperboloidOfOneSheet::ParametersOf(const P3d& p) const { return P2d(std::asinh(p.z / c_), Angle(p.y / b_, p.x / a_)); }

void HyperboloidOfTwoSheets::Def(const Color& col, Real a, Real b, Real c, Real h, int sheet, int n1, int n2) {
  RequirePositive("HyperboloidOfTwoSheets::Def", {a, b, c, h});
  if (sheet != 1 && sheet != -1) throw Error("HyperboloidOfTwoSheets::Def: the sheet is 1 (x > 0) or -1 (x < 0)");
  a_ = a, b_ = b, c_ = c;
  sheet_ = sheet;
  ParamSurface::Def(col, n1, n2, 0, h, 0, 2 * PI);
}

P3d HyperboloidOfTwoSheets::SurfacePoint(Real u, Real v) {
  return P3d(sheet_ * a_ * std::cosh(u), b_ * std::sinh(u) * std::cos(v), c_ * std::sinh(u) * std::sin(v));
}

P2d HyperboloidOfTwoSheets::ParametersOf(const P3d& p) const {
  return P2d(std::asinh(std::hypot(p.y / b_, p.z / c_)), Angle(p.z / c_, p.y / b_));
}

void EllipticParaboloid::Def(const Color& col, Real a, Real b, Real h, int n1, int n2) {
  RequirePositive("EllipticParaboloid::Def", {a, b, h});
  a_ = a, b_ = b;
  ParamSurface::Def(col, n1, n2, 0, h, 0, 2 * PI);
}

P3d EllipticParaboloid::SurfacePoint(Real u, Real v) { return P3d(a_ * u * std::cos(v), b_ * u * std::sin(v), u * u); }

void HyperbolicParaboloid::Def(const Color& col, Real a, Real b, Real h, int n1, int n2) {
  RequirePositive("HyperbolicParaboloid::Def", {a, b, h});
  a_ = a, b_ = b;
  ParamSurface::Def(col, n1, n2, -h, h, -h, h);
}

P3d HyperbolicParaboloid::SurfacePoint(Real u, Real v) { return P3d(a_ * u, b_ * v, u * u - v * v); }

void QuadricCone::Def(const Color& col, Real a, Real b, Real c, Real h, int n1, int n2) {
  RequirePositive("QuadricCone::Def", {a, b, c, h});
  a_ = a, b_ = b, c_ = c;
  ParamSurface::Def(col, n1, n2, 0, 2 * PI, -h, h);
}

P3d QuadricCone::SurfacePoint(Real u, Real v) { return P3d(a_ * v * std::cos(u), b_ * v * std::sin(u), c_ * v); }

void EllipticCylinder::Def(const Color& col, Real a, Real b, Real z1, Real z2, int n1, int n2) {
  RequirePositive("EllipticCylinder::Def", {a, b});
  a_ = a, b_ = b;
  ParamSurface::Def(col, n1, n2, 0, 2 * PI, z1, z2);
}

P3d EllipticCylinder::SurfacePoint(Real u, Real v) { return P3d(a_ * std::cos(u), b_ * std::sin(u), v); }

void ConfocalQuadrics::Def(Real a, Real b, Real c) {
  if (!(a > b && b > c && c > 0) || !std::isfinite(a))
    throw Error("ConfocalQuadrics::Def: the semi-axes need a > b > c > 0");
  a2_ = a * a, b2_ = b * b, c2_ = c * c;
}

std::array<Real, 3> ConfocalQuadrics::Through(const P3d& p) const {
  if (!(p.x != 0 && p.y != 0 && p.z != 0) || !std::isfinite(p.x + p.y + p.z))
    throw Error("ConfocalQuadrics::Through: the point lies on a coordinate plane (two members degenerate there)");
  // f( λ ) rises from −1 (λ → −∞) through the poles c², b², a², crossing zero once between each.
  auto f = [&](Real l) { return p.x * p.x / (a2_ - l) + p.y * p.y / (b2_ - l) + p.z * p.z / (c2_ - l) - 1; };
  auto inner = [](Real pole) { return 1e-14 * (1 + std::fabs(pole)); };
  Real low = c2_ - 1;
  while (f(low) > 0) low = c2_ - 2 * (c2_ - low);
  return {FindZero(f, low, c2_ - inner(c2_)), FindZero(f, c2_ + inner(c2_), b2_ - inner(b2_)),
          FindZero(f, b2_ + inner(b2_), a2_ - inner(a2_))};
}

Ellipsoid ConfocalQuadrics::EllipsoidMember(const Color& col, Real lambda) const {
  if (!(lambda < c2_)) throw Error("ConfocalQuadrics::EllipsoidMember: the ellipsoids have λ < c²");
  Ellipsoid e;
  e.Def(col, std::sqrt(a2_ - lambda), std::sqrt(b2_ - lambda), std::sqrt(c2_ - lambda));
  return e;
}

HyperboloidOfOneSheet ConfocalQuadrics::OneSheetMember(const Color& col, Real lambda, Real h) const {
  if (!(lambda > c2_ && lambda < b2_)) throw Error("ConfocalQuadrics::OneSheetMember: these hyperboloids have c² < λ < b²");
  HyperboloidOfOneSheet s;
  s.Def(col, std::sqrt(a2_ - lambda), std::sqrt(b2_ - lambda), std::sqrt(lambda - c2_), h);
  return s;
}

HyperboloidOfTwoSheets ConfocalQuadrics::TwoSheetsMember(const Color& col, Real lambda, Real h, int sheet) const {
  if (!(lambda > b2_ && lambda < a2_)) throw Error("ConfocalQuadrics::TwoSheetsMember: these hyperboloids have b² < λ < a²");
  HyperboloidOfTwoSheets s;
  s.Def(col, std::sqrt(a2_ - lambda), std::sqrt(lambda - b2_), std::sqrt(lambda - c2_), h, sheet);
  return s;
}

}  // namespace og
