#include "og/surfaces/trochoidal_sea.h"

#include <cmath>
#include <string>

#include "og/core/error.h"

namespace og {

namespace {
constexpr Real kGravity = 9.81;  // deep water: ω² = g k
}

void TrochoidalSea::Def(const Color& col, std::vector<TrochoidalWave> waves, int n, Real x1, Real x2, Real y1, Real y2) {
  Real steepness = 0;
  w_.clear();
  for (const TrochoidalWave& wave : waves) {
    if (!(wave.wavelength > 0) || !std::isfinite(wave.amplitude) || !std::isfinite(wave.direction))
      throw Error("TrochoidalSea::Def: every wave needs a positive wavelength and a finite amplitude and direction");
    const Real k = 2 * PI / wave.wavelength, a = Arc(wave.direction);
    w_.push_back({k * std::cos(a), k * std::sin(a), k, wave.amplitude, std::sqrt(kGravity * k), wave.phase});
    steepness += std::fabs(wave.amplitude) * k;
  }
  if (!(steepness < 1))
    throw Error("TrochoidalSea::Def: the waves are too steep (Σ amplitude · 2π / wavelength = " + std::to_string(steepness) +
                " must stay below 1, or the surface folds over)");
  waves_ = std::move(waves);
  ParamSurface::Def(col, n, n, x1, x2, y1, y2);
}

// A particle at rest in (x, y) runs on a circle: (x, y) − A k̂ sin θ horizontally, A cos θ up,
// θ = k · (x, y) − ω t + φ.
P3d TrochoidalSea::SurfacePoint(Real u, Real v) {
  P3d p(u, v, 0);
  for (const Wave& w : w_) {
    const Real theta = w.kx * u + w.ky * v - w.omega * time_ + w.phase, s = std::sin(theta);
    p.x -= w.amplitude * w.kx / w.k * s;
    p.y -= w.amplitude * w.ky / w.k * s;
    p.z += w.amplitude * std::cos(theta);
  }
  return p;
}

void TrochoidalSea::FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  su = V3d(1, 0, 0);
  sv = V3d(0, 1, 0);
  for (const Wave& w : w_) {
    const Real theta = w.kx * u + w.ky * v - w.omega * time_ + w.phase;
    const Real a = w.amplitude * std::cos(theta) / w.k, b = w.amplitude * std::sin(theta);
    su += V3d(-a * w.kx * w.kx, -a * w.ky * w.kx, -b * w.kx);
    sv += V3d(-a * w.kx * w.ky, -a * w.ky * w.ky, -b * w.ky);
  }
}

void TrochoidalSea::SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) {
  suu = suv = svv = V3d(0, 0, 0);
  for (const Wave& w : w_) {
    const Real theta = w.kx * u + w.ky * v - w.omega * time_ + w.phase;
    // ∂²/∂i∂j of ( −A k̂ sin θ, A cos θ ) is k_i k_j ( A k̂ sin θ, −A cos θ ).
    const Real s = w.amplitude * std::sin(theta) / w.k, c = w.amplitude * std::cos(theta);
    const V3d base(s * w.kx, s * w.ky, -c);
    suu += (w.kx * w.kx) * base;
    suv += (w.kx * w.ky) * base;
    svv += (w.ky * w.ky) * base;
  }
}

V3d TrochoidalSea::NormalVector(Real u, Real v) {
  V3d su, sv;
  FirstDerivatives(u, v, su, sv);
  return (su ^ sv).Normalized();  // never singular: the steepness stays below 1
}

void TrochoidalSea::GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) {
  const std::size_t n1 = us.size(), n2 = vs.size();
  for (std::size_t i = 0; i < n1; ++i)
    for (std::size_t j = 0; j < n2; ++j) points[i * n2 + j] = P3d(us[i], vs[j], 0);
  struct Partials {
    Real xu, yu, zu, xv, yv, zv;
  };
  std::vector<Partials> partials(normals ? n1 * n2 : 0, Partials{1, 0, 0, 0, 1, 0});
  // sin and cos of θ = ( kx u − ω t + φ ) + ky v from those of the two parts.
  scratch_.resize(2 * (n1 + n2));
  Real* su = scratch_.data();
  Real* cu = su + n1;
  Real* sv = cu + n1;
  Real* cv = sv + n2;
  for (const Wave& w : w_) {
    const Real shift = -w.omega * time_ + w.phase;
    for (std::size_t i = 0; i < n1; ++i) su[i] = std::sin(w.kx * us[i] + shift), cu[i] = std::cos(w.kx * us[i] + shift);
    for (std::size_t j = 0; j < n2; ++j) sv[j] = std::sin(w.ky * vs[j]), cv[j] = std::cos(w.ky * vs[j]);
    const Real hx = w.amplitude * w.kx / w.k, hy = w.amplitude * w.ky / w.k, a = w.amplitude;
    for (std::size_t i = 0; i < n1; ++i) {
      P3d* row = points + i * n2;
      for (std::size_t j = 0; j < n2; ++j) {
        const Real s = su[i] * cv[j] + cu[i] * sv[j], c = cu[i] * cv[j] - su[i] * sv[j];
        row[j].x -= hx * s;
        row[j].y -= hy * s;
        row[j].z += a * c;
        if (normals) {
          Partials& p = partials[i * n2 + j];
          p.xu -= hx * w.kx * c, p.yu -= hy * w.kx * c, p.zu -= a * w.kx * s;
          p.xv -= hx * w.ky * c, p.yv -= hy * w.ky * c, p.zv -= a * w.ky * s;
        }
      }
    }
  }
  if (!normals) return;
  for (std::size_t k = 0; k < n1 * n2; ++k) {
    const Partials& p = partials[k];
    const V3d n(p.yu * p.zv - p.zu * p.yv, p.zu * p.xv - p.xu * p.zv, p.xu * p.yv - p.yu * p.xv);
    normals[k] = n / n.Length();
  }
}

P2d TrochoidalSea::RestPositionAbove(Real x, Real y) {
  P2d q(x, y);
  for (int k = 0; k < 30; ++k) {
    const P3d p = SurfacePoint(q.x, q.y);
    const Real rx = p.x - x, ry = p.y - y;
    if (std::hypot(rx, ry) < 1e-13 * (1 + std::hypot(x, y))) break;
    V3d su, sv;
    FirstDerivatives(q.x, q.y, su, sv);
    const Real det = su.x * sv.y - su.y * sv.x;
    q.x -= (rx * sv.y - ry * sv.x) / det;
    q.y -= (su.x * ry - su.y * rx) / det;
  }
  return q;
}

Real TrochoidalSea::HeightAt(Real x, Real y) {
  const P2d q = RestPositionAbove(x, y);
  return SurfacePoint(q.x, q.y).z;
}

}  // namespace og
