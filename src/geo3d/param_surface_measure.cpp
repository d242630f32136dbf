// ParamSurface: area, integrals over the surface, closedness and the enclosed volume.
#include <array>
#include <cmath>
#include <random>
#include <string>

#include "og/core/cubature.h"
#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/geo3d/param_surface.h"

namespace og {

namespace {

// Whether the edges u = u1 and u = u2 (in_u) or v = v1 and v = v2 meet point for point, at 17
// samples along them, to `tolerance`.
bool OppositeEdgesMeet(ParamSurface& s, bool in_u, Real tolerance) {
  for (int j = 0; j <= 16; ++j) {
    const Real t = in_u ? s.v1 + (s.v2 - s.v1) * j / 16 : s.u1 + (s.u2 - s.u1) * j / 16;
    const P3d a = in_u ? s.Point(s.u1, t) : s.Point(t, s.v1), b = in_u ? s.Point(s.u2, t) : s.Point(t, s.v2);
    if (!Finite(a) || !Finite(b) || a.Distance(b) > tolerance) return false;
  }
  return true;
}

}  // namespace

Real ParamSurface::Size() {
  P3d lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
  for (int i = 0; i < n1_; ++i)
    for (int j = 0; j < n2_; ++j) {
      const P3d p = Point(u1 + (u2 - u1) * i / (n1_ - 1), v1 + (v2 - v1) * j / (n2_ - 1));
      if (!Finite(p)) continue;
      lo = P3d(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
      hi = P3d(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
    }
  const Real size = hi.x >= lo.x ? (hi - lo).Length() : 0;
  return size > 0 ? size : 1;
}

Real ParamSurface::IntegrateOverArea(const std::function<Real(Real, Real)>& f, Real tolerance, Real absolute) {
  const CubatureResult r = AdaptiveCubature(
      [&](Real u, Real v) {
        V3d su, sv;
        PlacedFirstDerivatives(u, v, su, sv);
        const Real element = (su ^ sv).Length();
        if (!std::isfinite(element)) return element;  // a surface not finite here: no integral
        return element > 0 ? f(u, v) * element : 0;   // singular points carry no area
      },
      u1, u2, v1, v2, tolerance, absolute);
  if (!std::isfinite(r.value))
    throw Error(Name() + "::IntegrateOverArea: the integrand is not finite on the parameter domain");
  return r.value;
}

Real ParamSurface::Area(Real tolerance) {
  if (!(u1 < u2) || !(v1 < v2)) throw Error(Name() + "::Area: the parameter domain is empty (u1 < u2 and v1 < v2 needed)");
  return IntegrateOverArea([](Real, Real) { return 1.0; }, tolerance, 0);
}

bool ParamSurface::IsClosedInU() { return OppositeEdgesMeet(*this, true, 1e-9 * Size()); }

bool ParamSurface::IsClosedInV() { return OppositeEdgesMeet(*this, false, 1e-9 * Size()); }

// The border of the parameter rectangle, run round once, is a closed chain on the surface; the
// surface is closed when this chain is zero: edges glued in opposite senses (the seams of a
// torus), edges shrunk to points (the poles of a sphere), or pieces of edges that cancel (the
// rims where the oloid's sheets meet). A chain is zero when every 1-form integrates to zero over
// it; a few random forms sin( a·x + b ) c·dx with frequencies on the scale of the surface find
// any piece that does not cancel (two rims opposite each other make a·x differ).
bool ParamSurface::IsClosed() {
  const Real size = Size();
  constexpr int kForms = 6;
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<Real> uniform(-1, 1);
  std::array<V3d, kForms> a, c;
  std::array<Real, kForms> b, sum{};
  for (int k = 0; k < kForms; ++k) {
    a[k] = V3d(uniform(random), uniform(random), uniform(random)) * (2 * PI * (1 + k % 3) / size);
    c[k] = V3d(uniform(random), uniform(random), uniform(random));
    b[k] = PI * uniform(random);
  }
  // The four edges counter-clockwise: (u1, v1) → (u2, v1) → (u2, v2) → (u1, v2) → (u1, v1).
  struct Edge {
    Real ua, va, ub, vb;
  };
  const Edge edges[4] = {{u1, v1, u2, v1}, {u2, v1, u2, v2}, {u2, v2, u1, v2}, {u1, v2, u1, v1}};
  static constexpr std::array<Real, 5> x = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                            0.9061798459386640};
  static constexpr std::array<Real, 5> w = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                            0.2369268850561891, 0.2369268850561891};
  constexpr int kPieces = 48;
  Real length = 0;
  for (const Edge& e : edges) {
    for (int piece = 0; piece < kPieces; ++piece)
      for (std::size_t node = 0; node < 5; ++node) {
        const Real s = (piece + 0.5 + 0.5 * x[node]) / kPieces;
        const Real u = e.ua + s * (e.ub - e.ua), v = e.va + s * (e.vb - e.va);
        const P3d p = Point(u, v);
        V3d su, sv;
        PlacedFirstDerivatives(u, v, su, sv);
        const V3d velocity = (e.ub - e.ua) * su + (e.vb - e.va) * sv;  // d/ds
        if (!Finite(p) || !std::isfinite(velocity.Length())) return false;
        const Real weight = w[node] * 0.5 / kPieces;
        length += weight * velocity.Length();
        for (int k = 0; k < kForms; ++k) sum[k] += weight * std::sin(a[k] * p.ToVector() + b[k]) * (c[k] * velocity);
      }
  }
  for (int k = 0; k < kForms; ++k)
    if (std::fabs(sum[k]) > 1e-7 * (length + size)) return false;
  return true;
}

Real ParamSurface::Volume(Real tolerance) {
  if (!(u1 < u2) || !(v1 < v2)) throw Error(Name() + "::Volume: the parameter domain is empty (u1 < u2 and v1 < v2 needed)");
  if (!IsClosed())
    throw Error(Name() + "::Volume: the surface is not closed (the border of its parameter domain does not cancel), so it "
                         "bounds no volume");
  // Measured from a point near the surface, so that the integrand does not cancel needlessly.
  const V3d centre = Point(0.5 * (u1 + u2), 0.5 * (v1 + v2)).ToVector();
  const Real size = Size();
  const CubatureResult r = AdaptiveCubature(
      [&](Real u, Real v) {
        V3d su, sv;
        PlacedFirstDerivatives(u, v, su, sv);
        return (Point(u, v).ToVector() - centre) * (su ^ sv) / 3;
      },
      u1, u2, v1, v2, tolerance, 1e-14 * size * size * size);
  if (!std::isfinite(r.value)) throw Error(Name() + "::Volume: the surface is not finite on its parameter domain");
  return std::fabs(r.value);
}

}  // namespace og
