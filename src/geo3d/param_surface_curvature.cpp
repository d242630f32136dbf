// ParamSurface: the fundamental forms and the curvatures of the placed surface.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "og/core/error.h"
#include "og/geo3d/param_surface.h"
#include "../fractals/parallel_rows.h"
#include "surface_stencil.h"

namespace og {

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

std::string At(Real u, Real v) { return "(u, v) = (" + std::to_string(u) + ", " + std::to_string(v) + ")"; }

// The forms from the derivatives; false where the surface is singular (su × sv = 0) or not finite.
bool FormsOf(const SurfaceDerivatives& d, FundamentalForms& f) {
  f.E = d.su * d.su;
  f.F = d.su * d.sv;
  f.G = d.sv * d.sv;
  const V3d cross = d.su ^ d.sv;
  const Real length = cross.Length();
  if (!(length > 1e-14 * std::sqrt(f.E * f.G)) || !std::isfinite(length)) return false;
  const V3d n = cross / length;
  f.L = d.suu * n;
  f.M = d.suv * n;
  f.N = d.svv * n;
  return true;
}

Real CurvatureOf(const FundamentalForms& f, CurvatureKind kind) {
  const Real det = f.E * f.G - f.F * f.F;
  return kind == CurvatureKind::Gaussian ? (f.L * f.N - f.M * f.M) / det : (f.E * f.N - 2 * f.F * f.M + f.G * f.L) / (2 * det);
}

}  // namespace

Real FundamentalForms::AreaElement() const { return std::sqrt(std::max(E * G - F * F, Real(0))); }

FundamentalForms ParamSurface::Forms(Real u, Real v) {
  FundamentalForms f;
  if (!FormsOf(Derivatives(u, v), f))
    throw Error(Name() + "::Forms: the surface is singular (su × sv = 0) or not finite at " + At(u, v));
  return f;
}

Real ParamSurface::GaussianCurvature(Real u, Real v) { return CurvatureOf(Forms(u, v), CurvatureKind::Gaussian); }

Real ParamSurface::MeanCurvature(Real u, Real v) { return CurvatureOf(Forms(u, v), CurvatureKind::Mean); }

PrincipalCurvature ParamSurface::Principal(Real u, Real v) {
  const SurfaceDerivatives d = Derivatives(u, v);
  const Real E = d.su * d.su, F = d.su * d.sv, G = d.sv * d.sv;
  const Real det = E * G - F * F;
  const V3d cross = d.su ^ d.sv;
  const Real length = cross.Length();
  if (!(length > 1e-14 * std::sqrt(E * G)) || !std::isfinite(length) || !(det > 0))
    throw Error(Name() + "::Principal: the surface is singular (su × sv = 0) or not finite at " + At(u, v));
  const V3d n = cross / length;
  const Real L = d.suu * n, M = d.suv * n, N = d.svv * n;
  // The shape operator in the orthonormal tangent frame e1 = su/|su|, e2 = n × e1, a symmetric
  // 2 × 2 matrix whose eigenvectors are found stably by one angle.
  const V3d e1 = d.su / std::sqrt(E), e2 = n ^ e1;
  const V2d q1(1 / std::sqrt(E), 0);                         // e1 in parameters
  const V2d q2 = ((d.sv * e2) / det) * V2d(-F, E);           // e2 in parameters: I⁻¹ (su·e2, sv·e2)
  auto second = [&](const V2d& x, const V2d& y) { return L * x.x * y.x + M * (x.x * y.y + x.y * y.x) + N * x.y * y.y; };
  const Real a = second(q1, q1), b = second(q1, q2), c = second(q2, q2);
  const Real mean = 0.5 * (a + c), radius = std::hypot(0.5 * (a - c), b);
  const Real theta = 0.5 * std::atan2(2 * b, a - c);
  const Real cs = std::cos(theta), sn = std::sin(theta);
  PrincipalCurvature k;
  k.k1 = mean + radius;
  k.k2 = mean - radius;
  k.d1 = cs * e1 + sn * e2;
  k.d2 = -sn * e1 + cs * e2;
  k.p1 = cs * q1 + sn * q2;
  k.p2 = -sn * q1 + cs * q2;
  return k;
}

void ParamSurface::PrincipalCurvatures(Real u, Real v, Real& k1, Real& k2, V3d& d1, V3d& d2) {
  const PrincipalCurvature k = Principal(u, v);
  k1 = k.k1;
  k2 = k.k2;
  d1 = k.d1;
  d2 = k.d2;
}

namespace {

// Below this many vertices starting a thread costs more than its share of the grid saves.
constexpr int kThreadedGrid = 1024;

// The curvature at one vertex of the grid. A surface that writes only SurfacePoint gets its
// derivatives from the compact stencil (surface_stencil.h), less than half the single-point
// path's surface points; a vertex where the stencil declines, and every vertex of a surface with
// its own derivatives, goes through Forms.
Real VertexCurvature(ParamSurface& s, Real u, Real v, bool stencil, CurvatureKind kind) {
  Real value = kNaN;
  SurfaceDerivatives d;
  FundamentalForms f;
  if (stencil && StencilDerivatives(s, u, v, d) && FormsOf(d, f)) value = CurvatureOf(f, kind);
  // At a singular point (a pole) the value is its limit: taken a hair's breadth inside.
  const Real du = 1e-6 * (s.u2 - s.u1), dv = 1e-6 * (s.v2 - s.v1);
  for (const Real shift : {0.0, 1.0, 100.0}) {
    if (std::isfinite(value)) break;
    try {
      const Real a = std::clamp(u + shift * du * (u < 0.5 * (s.u1 + s.u2) ? 1 : -1), s.u1, s.u2);
      const Real b = std::clamp(v + shift * dv * (v < 0.5 * (s.v1 + s.v2) ? 1 : -1), s.v1, s.v2);
      value = CurvatureOf(s.Forms(a, b), kind);
    } catch (const Error&) {
    }
  }
  return value;
}

}  // namespace

// Every vertex is computed alone from the same samples whichever thread takes its row, so the
// grid is the same for any number of threads. Only a surface that writes only SurfacePoint is
// shared among threads: the ones with their own derivatives (the spline surfaces, whose caches
// are filled on first use) are several times faster already.
std::vector<Real> ParamSurface::CurvatureGrid(CurvatureKind kind) {
  std::vector<Real> values(static_cast<std::size_t>(n1_) * static_cast<std::size_t>(n2_));
  // This also evaluates the surface once on the calling thread, before any other.
  const bool stencil = UsesNumericDerivatives(*this, 0.5 * (u1 + u2), 0.5 * (v1 + v2));
  auto row = [&](int i) {
    const Real u = u1 + (u2 - u1) * i / (n1_ - 1);
    for (int j = 0; j < n2_; ++j)
      values[static_cast<std::size_t>(i * n2_ + j)] = VertexCurvature(*this, u, v1 + (v2 - v1) * j / (n2_ - 1), stencil, kind);
  };
  if (!stencil || threads_ == 1 || n1_ * n2_ < kThreadedGrid)
    for (int i = 0; i < n1_; ++i) row(i);
  else
    fractals_detail::ParallelRows(n1_, threads_, row);
  return values;
}

}  // namespace og
