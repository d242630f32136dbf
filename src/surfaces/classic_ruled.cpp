#include "og/surfaces/classic_ruled.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

void MoebiusStrip::Def(const Color& col, Real R, Real width, int n1, int n2) {
  if (!(R > 0) || !(width > 0) || !(width < 2 * R)) throw Error("MoebiusStrip::Def: needs R > 0 and 0 < width < 2R");
  R_ = R;
  RuledSurface::Def(col, n1, n2, 0, 2 * PI, -0.5 * width, 0.5 * width);
}

P3d MoebiusStrip::DirectrixPoint(Real u) { return P3d(R_ * std::cos(u), R_ * std::sin(u), 0); }

V3d MoebiusStrip::DirectionVector(Real u) {
  return V3d(std::cos(u / 2) * std::cos(u), std::cos(u / 2) * std::sin(u), std::sin(u / 2));
}

void PlueckerConoid::Def(const Color& col, Real c, Real radius, int n, int n1, int n2) {
  if (!(radius > 0) || !std::isfinite(c) || n < 1) throw Error("PlueckerConoid::Def: needs radius > 0 and n ≥ 1");
  c_ = c;
  n_ = n;
  RuledSurface::Def(col, n1, n2, 0, PI, -radius, radius);
}

void Helicoid::Def(const Color& col, Real p, Real radius, Real a1, Real a2, int n1, int n2) {
  if (!(radius > 0) || !std::isfinite(p)) throw Error("Helicoid::Def: needs a finite parameter and radius > 0");
  p_ = p;
  RuledSurface::Def(col, n1, n2, a1, a2, -radius, radius);
}

void TangentDevelopable::Def(const Color& col, ParamCurve3d& curve, Real a1, Real a2, int n1, int n2) {
  curve_ = &curve;
  RuledSurface::Def(col, n1, n2, curve.u1, curve.u2, a1, a2);
}

V3d TangentDevelopable::DirectionVector(Real u) {
  const V3d t = curve_->FirstDerivative(u);
  const Real length = t.Length();
  return length > 0 ? t / length : V3d(0, 0, 0);
}

}  // namespace og
