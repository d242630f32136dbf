// ParamSurface: the partial derivatives of a surface that only writes SurfacePoint — extrapolated
// central differences — and the derivatives, normal and tangent plane of the placed surface.
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <typeinfo>

#include "og/core/error.h"
#include "og/core/ridders.h"
#include "og/geo3d/param_surface.h"
#include "og/geo3d/regular_unit_normal.h"
#include "surface_stencil.h"

namespace og {

static Real Norm(const V3d& v) { return v.Length(); }

namespace {

// The step as a fraction of the parameter interval: h⁶ truncation against ε/h² rounding balance
// near 1e-3 for surfaces that vary on the scale of their interval.
constexpr Real kStep = 1.5e-3;
constexpr Real kEpsilon = std::numeric_limits<Real>::epsilon();

bool Finite(const V3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool Finite(const P3d& p) { return Finite(p.ToVector()); }

// Samples g(±1), g(±2), g(±3) of a surface point moving with unit steps along a line of the
// parameter plane, and g(0). Central differences at the steps 1, 2, 3 have errors in even powers
// of the step; weights 1.5, −0.6, 0.1 remove the h² and h⁴ terms (the sixth-order stencil),
// and the fourth-order combination of steps 1 and 2 tells how far it is to be trusted.
struct Line {
  P3d plus[3], minus[3];
  bool finite = true;

  template <class Point>
  Line(Point&& point) {  // point(k) for k = ±1, ±2, ±3
    for (int k = 1; k <= 3; ++k) {
      plus[k - 1] = point(k);
      minus[k - 1] = point(-k);
      finite = finite && Finite(plus[k - 1]) && Finite(minus[k - 1]);
    }
  }
  // First derivative per unit step, and its error estimate.
  V3d First(Real& error) const {
    V3d d[3];
    for (int k = 0; k < 3; ++k) d[k] = (plus[k] - minus[k]) / (2.0 * (k + 1));
    const V3d sixth = 1.5 * d[0] - 0.6 * d[1] + 0.1 * d[2];
    error = (sixth - (4.0 * d[0] - d[1]) / 3.0).Length();
    return sixth;
  }
  // Second derivative per unit step², and its error estimate.
  V3d Second(const P3d& centre, Real& error) const {
    V3d q[3];
    for (int k = 0; k < 3; ++k) q[k] = ((plus[k] - centre) + (minus[k] - centre)) / Real((k + 1) * (k + 1));
    const V3d sixth = 1.5 * q[0] - 0.6 * q[1] + 0.1 * q[2];
    error = (sixth - (4.0 * q[0] - q[1]) / 3.0).Length();
    return sixth;
  }
};

// Whether an extrapolated derivative (per unit step) is as good as the differences allow:
// its estimated error is within rounding of the coordinates or a millionth of its size.
bool Trusted(const V3d& d, Real error, Real coordinates, Real rounding) {
  return std::isfinite(error) && error <= std::max(1e-6 * d.Length(), rounding * kEpsilon * (coordinates + d.Length()));
}

}  // namespace

std::string ParamSurface::Name() const {
  if (!name_.empty()) return name_;
  // typeid's name is mangled: "N2og6SphereE" or "12MyParaboloid"; keep the last identifier.
  std::string mangled = typeid(*this).name();
  std::string best;
  for (std::size_t i = 0; i < mangled.size();) {
    if (!std::isdigit(static_cast<unsigned char>(mangled[i]))) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    while (i < mangled.size() && std::isdigit(static_cast<unsigned char>(mangled[i]))) length = 10 * length + (mangled[i++] - '0');
    if (length == 0 || i + length > mangled.size()) break;
    best = mangled.substr(i, length);
    i += length;
  }
  return best.empty() ? "ParamSurface" : best;
}

void ParamSurface::NumericFirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  const Real hu = kStep * (u2 - u1), hv = kStep * (v2 - v1);
  const Line along_u([&](int k) { return SurfacePoint(u + k * hu, v); });
  const Line along_v([&](int k) { return SurfacePoint(u, v + k * hv); });
  const Real size = 0.5 * (along_u.plus[0].ToVector() + along_u.minus[0].ToVector()).Length();
  Real eu = 0, ev = 0;
  const V3d du = along_u.First(eu), dv = along_v.First(ev);
  su = du / hu;
  sv = dv / hv;
  if (!along_u.finite || !Trusted(du, eu, size, 1e3))
    su = RiddersLimit<V3d>([&](Real h) { return (SurfacePoint(u + h, v) - SurfacePoint(u - h, v)) / (2 * h); }, hu);
  if (!along_v.finite || !Trusted(dv, ev, size, 1e3))
    sv = RiddersLimit<V3d>([&](Real h) { return (SurfacePoint(u, v + h) - SurfacePoint(u, v - h)) / (2 * h); }, hv);
}

void ParamSurface::NumericSecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) {
  const Real hu = 2 * kStep * (u2 - u1), hv = 2 * kStep * (v2 - v1);
  const P3d centre = SurfacePoint(u, v);
  const Line along_u([&](int k) { return SurfacePoint(u + k * hu, v); });
  const Line along_v([&](int k) { return SurfacePoint(u, v + k * hv); });
  const Line rising([&](int k) { return SurfacePoint(u + k * hu, v + k * hv); });
  const Line falling([&](int k) { return SurfacePoint(u + k * hu, v - k * hv); });
  const Real size = centre.ToVector().Length();
  Real eu = 0, ev = 0, er = 0, ef = 0;
  const V3d qu = along_u.Second(centre, eu), qv = along_v.Second(centre, ev);
  const V3d qr = rising.Second(centre, er), qf = falling.Second(centre, ef);
  suu = qu / (hu * hu);
  svv = qv / (hv * hv);
  // Along (hu, ±hv) the second derivative is suu hu² ± 2 suv hu hv + svv hv².
  suv = (qr - qf) / (4 * hu * hv);
  const P3d c = centre;
  if (!Finite(centre) || !along_u.finite || !Trusted(qu, eu, size, 1e4))
    suu = RiddersLimit<V3d>(
        [&](Real h) { return ((SurfacePoint(u + h, v) - c) + (SurfacePoint(u - h, v) - c)) / (h * h); }, hu);
  if (!Finite(centre) || !along_v.finite || !Trusted(qv, ev, size, 1e4))
    svv = RiddersLimit<V3d>(
        [&](Real h) { return ((SurfacePoint(u, v + h) - c) + (SurfacePoint(u, v - h) - c)) / (h * h); }, hv);
  if (!rising.finite || !falling.finite || !Trusted(qr, er, size, 1e4) || !Trusted(qf, ef, size, 1e4)) {
    const Real ratio = hv / hu;
    suv = RiddersLimit<V3d>(
        [&](Real h) {
          const Real k = ratio * h;
          return ((SurfacePoint(u + h, v + k) - SurfacePoint(u + h, v - k)) -
                  (SurfacePoint(u - h, v + k) - SurfacePoint(u - h, v - k))) / (4 * h * k);
        },
        hu);
  }
}

void ParamSurface::FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) { NumericFirstDerivatives(u, v, su, sv); }

void ParamSurface::SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) {
  NumericSecondDerivativesRan() = true;  // the surface writes only SurfacePoint (surface_stencil.h)
  NumericSecondDerivatives(u, v, suu, suv, svv);
}

bool RegularUnitNormal(const V3d& su, const V3d& sv, V3d& n) {
  const V3d c = su ^ sv;
  const Real a = su.Length(), b = sv.Length(), length = c.Length();
  if (!(length > 1e-10 * a * b) || !(a > 1e-9 * b) || !(b > 1e-9 * a) || !std::isfinite(length)) return false;
  n = c / length;
  return true;
}

// The normalised su × sv; at a singular point (a pole, an apex) its limit from inside the
// domain, through the mixed second derivative; zero where it has none.
V3d ParamSurface::NormalVector(Real u, Real v) {
  V3d su, sv, n;
  FirstDerivatives(u, v, su, sv);
  if (RegularUnitNormal(su, sv, n)) return n;
  if (!Finite(su) || !Finite(sv)) return V3d(0, 0, 0);
  // A singular point such as a pole. Where su vanishes along a border v = const, inside the
  // domain su ≈ δ suv for a step δ into it, so su × sv tends to sign( δ ) suv × sv (and to
  // sign( δ ) su × suv where sv vanishes): the sign says from which side the domain lies.
  const Real into_u = u - u1 <= u2 - u ? 1 : -1, into_v = v - v1 <= v2 - v ? 1 : -1;
  V3d suu, suv, svv;
  SecondDerivatives(u, v, suu, suv, svv);
  const Real a = su.Length(), b = sv.Length();
  if (a <= 1e-8 * b) n = into_v * (suv ^ sv);
  else if (b <= 1e-8 * a) n = into_u * (su ^ suv);
  else n = V3d(0, 0, 0);
  Real length = n.Length();
  if (length > 0 && std::isfinite(length)) return n / length;
  // Both derivatives vanish, or they are parallel: the normal a little inside the domain.
  FirstDerivatives(u + 1e-7 * (u2 - u1) * into_u, v + 1e-7 * (v2 - v1) * into_v, su, sv);
  return RegularUnitNormal(su, sv, n) ? n : V3d(0, 0, 0);
}

void ParamSurface::PlacedFirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  FirstDerivatives(u, v, su, sv);
  if (placed_) {
    su = placement_ * su;
    sv = placement_ * sv;
  }
}

SurfaceDerivatives ParamSurface::Derivatives(Real u, Real v, bool second_order) {
  SurfaceDerivatives d;
  d.point = Place(SurfacePoint(u, v));
  FirstDerivatives(u, v, d.su, d.sv);
  if (second_order) SecondDerivatives(u, v, d.suu, d.suv, d.svv);
  if (placed_) {
    d.su = placement_ * d.su;
    d.sv = placement_ * d.sv;
    d.suu = placement_ * d.suu;
    d.suv = placement_ * d.suv;
    d.svv = placement_ * d.svv;
  }
  return d;
}

Plane ParamSurface::TangentPlane(Real u, Real v) {
  const P3d p = Point(u, v);
  const V3d n = Normal(u, v);
  if (!Finite(p) || !(n.Length() > 0))
    throw Error(Name() + "::TangentPlane: no tangent plane at (u, v) = (" + std::to_string(u) + ", " + std::to_string(v) +
                "): the surface is singular or not finite there");
  return Plane(p, n);
}

StrL3d ParamSurface::NormalLine(Real u, Real v) {
  const P3d p = Point(u, v);
  const V3d n = Normal(u, v);
  if (!Finite(p) || !(n.Length() > 0))
    throw Error(Name() + "::NormalLine: no normal at (u, v) = (" + std::to_string(u) + ", " + std::to_string(v) +
                "): the surface is singular or not finite there");
  return StrL3d(p, n);
}

}  // namespace og
