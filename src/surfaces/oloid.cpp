#include "og/surfaces/oloid.h"

#include <algorithm>
#include <cmath>

#include "og/core/error.h"

namespace og {

void Oloid::Def(const Color& col, Real r, int n1, int n2) {
  if (!(r > 0) || !std::isfinite(r)) throw Error("Oloid::Def: the radius must be positive");
  r_ = r;
  ParamSurface::Def(col, n1, n2, 0, 2 * PI, 0, 1);
}

void Oloid::CircleParameters(Real u, Real& t, Real& s) const {
  const Real c = std::cos(u), d = std::sin(u);
  // cos( ρ c ) cos( ρ d ) = 1/2: between π/3 (on the axes) and π/(2√2) (on the diagonals).
  Real rho = 1.08;
  for (int k = 0; k < 30; ++k) {
    const Real g = std::cos(rho * c) * std::cos(rho * d) - 0.5;
    const Real dg = -c * std::sin(rho * c) * std::cos(rho * d) - d * std::cos(rho * c) * std::sin(rho * d);
    const Real step = g / dg;
    rho -= step;
    if (std::fabs(step) < 1e-16) break;
  }
  t = PI + 2 * rho * c;
  s = 2 * rho * d;
}

void Oloid::GeneratorEnds(Real u, P3d& p, P3d& q) const {
  Real t, s;
  CircleParameters(u, t, s);
  p = P3d(r_ * std::cos(t), r_ * std::sin(t), 0);
  q = P3d(r_ + r_ * std::cos(s), 0, r_ * std::sin(s));
}

P3d Oloid::SurfacePoint(Real u, Real v) {
  P3d p, q;
  GeneratorEnds(u, p, q);
  return p + v * (q - p);
}

}  // namespace og
