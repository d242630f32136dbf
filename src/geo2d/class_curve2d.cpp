#include "og/geo2d/class_curve2d.h"

#include <cmath>
#include <limits>

#include "og/core/finite.h"
#include "og/core/ridders.h"

namespace og {

namespace {

// The tangent as n·X = c (or a derivative of these coefficients), with the arithmetic that
// RiddersLimit needs.
struct LineCoefficients {
  V2d n;
  Real c = 0;
  LineCoefficients operator+(const LineCoefficients& o) const { return {n + o.n, c + o.c}; }
  LineCoefficients operator-(const LineCoefficients& o) const { return {n - o.n, c - o.c}; }
  LineCoefficients operator*(Real f) const { return {f * n, f * c}; }
};
Real Norm(const LineCoefficients& l) { return std::fmax(l.n.Length(), std::fabs(l.c)); }

}  // namespace

P2d ClassCurve2d::CurvePoint(Real u) {
  auto line = [&](Real t) {
    const StrL2d s = Tangent(t);
    const V2d n = s.GetDir().Normal();
    return LineCoefficients{n, n * s.GetPoint().ToVector()};
  };
  const LineCoefficients l = line(u);
  // The point where n·X = c meets n'·X = c' (Cramer's rule), with the derivatives extrapolated
  // from central differences of first step h.
  auto contact = [&](Real h) {
    const LineCoefficients d =
        RiddersLimit<LineCoefficients>([&](Real s) { return (line(u + s) - line(u - s)) * (1 / (2 * s)); }, h);
    const Real det = Cross(l.n, d.n);
    if (det == 0) return P2d(std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::quiet_NaN());
    return P2d((l.c * d.n.y - l.n.y * d.c) / det, (l.n.x * d.c - l.c * d.n.x) / det);
  };
  // Tangents that turn fast on a short stretch of the parameter (rays reflected again and again,
  // conic_caustic) defeat differences of the usual step: the step shrinks until two of them agree.
  P2d p = contact(Step());
  for (Real h = Step() / 30; h > Step() * 1e-7; h /= 30) {
    const P2d q = contact(h);
    if (!Finite(p) || !Finite(q) || p.Distance(q) <= 1e-7 * (1 + std::fabs(p.x) + std::fabs(p.y))) return q;
    p = q;
  }
  return p;
}

}  // namespace og
