#include "og/geo3d/associated_curve3d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "og/core/error.h"
#include "og/core/gauss_legendre.h"

namespace og {

namespace {

constexpr int kTableIntervals = 512;

P3d NotFinite() {
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  return P3d(nan, nan, nan);
}

}  // namespace

void AssociatedCurve3d::Start(const Color& col, ParamCurve3d& curve, Kind kind, int n, const char* who) {
  if (&curve == this) throw Error(std::string("AssociatedCurve3d::") + who + ": a curve cannot be derived from itself");
  curve_ = &curve;
  kind_ = kind;
  Def(col, n, curve.u1, curve.u2);
}

AssociatedCurve3d& AssociatedCurve3d::DefSphericalIndicatrix(const Color& col, ParamCurve3d& curve, FrenetVector which,
                                                             const P3d& center, Real radius, int n) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw Error("AssociatedCurve3d::DefSphericalIndicatrix: the radius of the sphere must be positive");
  which_ = which;
  center_ = center;
  radius_ = radius;
  Start(col, curve, INDICATRIX, n, "DefSphericalIndicatrix");
  return *this;
}

AssociatedCurve3d& AssociatedCurve3d::DefCurvatureCenters(const Color& col, ParamCurve3d& curve, int n) {
  Start(col, curve, CURVATURE_CENTERS, n, "DefCurvatureCenters");
  return *this;
}

AssociatedCurve3d& AssociatedCurve3d::DefOsculatingSphereCenters(const Color& col, ParamCurve3d& curve, int n) {
  Start(col, curve, SPHERE_CENTERS, n, "DefOsculatingSphereCenters");
  return *this;
}

AssociatedCurve3d& AssociatedCurve3d::DefEvolute(const Color& col, ParamCurve3d& curve, Real c_degrees, int n) {
  // θ( u ) on a table: five-point Gauss–Legendre on each interval, with the derivative τ |r'| at
  // the nodes for cubic Hermite interpolation between them.
  const Real a = curve.u1, b = curve.u2;
  if (!(a < b)) throw Error("AssociatedCurve3d::DefEvolute: the curve's parameter interval is empty");
  auto rate = [&](Real u) { return curve.Torsion(u) * curve.FirstDerivative(u).Length(); };
  theta_.assign(kTableIntervals + 1, 0);
  dtheta_.assign(kTableIntervals + 1, 0);
  dtheta_[0] = rate(a);
  for (int i = 1; i <= kTableIntervals; ++i) {
    const Real u0 = a + (b - a) * (i - 1) / kTableIntervals, u1 = a + (b - a) * i / kTableIntervals;
    theta_[static_cast<std::size_t>(i)] = theta_[static_cast<std::size_t>(i - 1)] + GaussLegendre5(rate, u0, u1, 1);
    dtheta_[static_cast<std::size_t>(i)] = rate(u1);
  }
  c_ = Arc(c_degrees);
  Start(col, curve, EVOLUTE, n, "DefEvolute");
  return *this;
}

AssociatedCurve3d& AssociatedCurve3d::DefBertrandMate(const Color& col, ParamCurve3d& curve, Real a, int n) {
  if (!std::isfinite(a)) throw Error("AssociatedCurve3d::DefBertrandMate: the distance a is not finite");
  a_ = a;
  Start(col, curve, BERTRAND_MATE, n, "DefBertrandMate");
  return *this;
}

Real AssociatedCurve3d::TorsionAngle(Real u) const {
  if (theta_.empty()) throw Error("AssociatedCurve3d::TorsionAngle: only an evolute has the torsion angle table (DefEvolute)");
  const Real a = curve_->u1, b = curve_->u2;
  const Real x = std::clamp((u - a) / (b - a) * kTableIntervals, 0.0, static_cast<Real>(kTableIntervals));
  const int i = std::min(static_cast<int>(x), kTableIntervals - 1);
  const Real s = x - i, h = (b - a) / kTableIntervals;
  const auto k = static_cast<std::size_t>(i);
  // Cubic Hermite between the nodes i and i + 1.
  const Real h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s), h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * theta_[k] + h10 * h * dtheta_[k] + h01 * theta_[k + 1] + h11 * h * dtheta_[k + 1];
}

P3d AssociatedCurve3d::CurvePoint(Real u) {
  if (!curve_) throw Error("AssociatedCurve3d::CurvePoint: the curve is not defined (one of the Def methods)");
  ParamCurve3d& c = *curve_;
  try {
    V3d t, n, b;
    c.FrenetFrame(u, t, n, b);
    switch (kind_) {
      case INDICATRIX: return center_ + radius_ * (which_ == TANGENT_VECTOR ? t : which_ == PRINCIPAL_NORMAL ? n : b);
      case CURVATURE_CENTERS: return c.CurvePoint(u) + c.RadiusOfCurvature(u) * n;
      case SPHERE_CENTERS: return c.OsculatingSphereCenter(u);
      case EVOLUTE: {
        const Real angle = TorsionAngle(u) - c_;
        if (std::fabs(std::cos(angle)) < 1e-9) return NotFinite();
        const Real rho = c.RadiusOfCurvature(u);
        return c.CurvePoint(u) + rho * n - (rho * std::tan(angle)) * b;
      }
      case BERTRAND_MATE: return c.CurvePoint(u) + a_ * n;
      case NONE: break;
    }
  } catch (const Error&) {
    return NotFinite();  // no moving frame here (an inflection): a gap in the drawing
  }
  return NotFinite();
}

}  // namespace og
