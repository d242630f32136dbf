#include "og/surfaces/oloid.h"

#include <algorithm>
#include <cmath>

#include "og/core/error.h"

namespace og {

void Oloid::Def(const Color& col, Real r, int n1, int n2) {
  if (!(r > 0) || !std::isfinite(r)) throw Error("Oloid::Def: the radius must be positive");
  r_ = r;
  ParamSurface::Def(col, n1, n2, 0, 4, 0, 1);
}

void Oloid::CircleParameters(Real u, Real& t, Real& s) const {
  // Closed in u: the derivatives' differences at u = 0 look across to u = 4.
  u = std::fmod(u, Real(4));
  if (u < 0) u += 4;
  const int quarter = std::min(static_cast<int>(u), 3);
  const Real f = u - quarter;
  // Quarters 0 and 2 run φ upward, 1 and 3 downward, so that neighbours meet continuously.
  const Real phi = (quarter % 2 == 0) ? PI / 6 + (2 * PI / 3) * f : 5 * PI / 6 - (2 * PI / 3) * f;
  // sin( t/2 ) cos( s/2 ) = 1/2 with α = s/2, β = t/2, φ = α + β: sin( φ − 2α ) = 1 − sin φ.
  const Real alpha = 0.5 * (phi - std::asin(std::clamp(1 - std::sin(phi), Real(-1), Real(1))));
  const Real beta = phi - alpha;
  const bool mirrored_t = quarter == 1 || quarter == 2;  // y < 0
  const bool lower = quarter >= 2;                       // z < 0
  t = mirrored_t ? 2 * PI - 2 * beta : 2 * beta;
  s = lower ? -2 * alpha : 2 * alpha;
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
