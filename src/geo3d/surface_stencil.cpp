// SurfaceStencil: fourth-order derivatives from 17 surface points (see surface_stencil.h).
#include "surface_stencil.h"

#include <cmath>

#include "og/core/finite.h"

namespace og {

namespace {

// The step as a fraction of the parameter interval. Fourth-order second differences have
// truncation h⁴ f⁽⁶⁾ / 90 and rounding 64 ε |f| / (12 h²): for a surface that varies on the scale of
// its interval they balance near 2e-3, for one that varies six times faster (a torus over 2π) near
// 3e-4; 1.5e-3 keeps both near 1e-10 of the surface's size.
constexpr Real kStep = 1.5e-3;

// Samples at ±1, ±2 steps along a line of the parameter plane.
struct Line {
  P3d p1, m1, p2, m2;
  bool Finite() const { return og::Finite(p1) && og::Finite(m1) && og::Finite(p2) && og::Finite(m2); }
  // First derivative per step: (8 (f₁ − f₋₁) − (f₂ − f₋₂)) / 12.
  V3d First() const { return (8.0 * (p1 - m1) - (p2 - m2)) / 12.0; }
  // Second derivative per step²: (16 (f₁ + f₋₁) − (f₂ + f₋₂) − 30 f₀) / 12, as differences from
  // the centre so that the coordinates' size cancels before the weights.
  V3d Second(const P3d& c, V3d& second_order) const {
    const V3d q1 = (p1 - c) + (m1 - c), q2 = (p2 - c) + (m2 - c);
    second_order = q1;
    return (16.0 * q1 - q2) / 12.0;
  }
};

template <class Point>
Line Sample(Point&& point) {
  return Line{point(1), point(-1), point(2), point(-2)};
}

// Whether a fourth-order estimate agrees with the second-order one: their difference is the h²
// term, which for a surface well scaled to its interval is far below the second differences'
// size at the point (`scale`, all four lines together, so that a derivative that vanishes there
// is not held to its own size).
bool Agrees(const V3d& fourth, const V3d& second, Real scale) { return (fourth - second).Length() <= 1e-3 * scale; }

}  // namespace

bool& NumericSecondDerivativesRan() {
  thread_local bool ran = false;
  return ran;
}

bool UsesNumericDerivatives(ParamSurface& surface, Real u, Real v) {
  NumericSecondDerivativesRan() = false;
  V3d suu, suv, svv;
  surface.SecondDerivatives(u, v, suu, suv, svv);
  const bool numeric = NumericSecondDerivativesRan();
  NumericSecondDerivativesRan() = false;
  return numeric;
}

// The samples are taken in the surface's own coordinates and only the results are placed: one
// placement for the point and five turns of vectors instead of seventeen placed points.
bool StencilDerivatives(ParamSurface& s, Real u, Real v, SurfaceDerivatives& d) {
  const Real hu = kStep * (s.u2 - s.u1), hv = kStep * (s.v2 - s.v1);
  const P3d centre = s.SurfacePoint(u, v);
  const Line along_u = Sample([&](int k) { return s.SurfacePoint(u + k * hu, v); });
  const Line along_v = Sample([&](int k) { return s.SurfacePoint(u, v + k * hv); });
  const Line rising = Sample([&](int k) { return s.SurfacePoint(u + k * hu, v + k * hv); });
  const Line falling = Sample([&](int k) { return s.SurfacePoint(u + k * hu, v - k * hv); });
  if (!Finite(centre) || !along_u.Finite() || !along_v.Finite() || !rising.Finite() || !falling.Finite()) return false;
  const Real size = centre.ToVector().Length() + (along_u.p1 - along_u.m1).Length() + (along_v.p1 - along_v.m1).Length();
  V3d qu2, qv2, qr2, qf2;
  const V3d qu = along_u.Second(centre, qu2), qv = along_v.Second(centre, qv2);
  const V3d qr = rising.Second(centre, qr2), qf = falling.Second(centre, qf2);
  const Real scale = qu.Length() + qv.Length() + qr.Length() + qf.Length() + 1e-9 * size;
  if (!Agrees(qu, qu2, scale) || !Agrees(qv, qv2, scale) || !Agrees(qr, qr2, scale) || !Agrees(qf, qf2, scale))
    return false;
  d.point = s.Place(centre);
  d.su = s.PlaceVector(along_u.First() / hu);
  d.sv = s.PlaceVector(along_v.First() / hv);
  d.suu = s.PlaceVector(qu / (hu * hu));
  d.svv = s.PlaceVector(qv / (hv * hv));
  // Along (hu, ±hv) the second derivative is suu hu² ± 2 suv hu hv + svv hv².
  d.suv = s.PlaceVector((qr - qf) / (4 * hu * hv));
  return true;
}

}  // namespace og
