// Unit normals of a parametrised surface from its derivatives, with the limit at collapsed borders
// (a pole of a sphere, the apex of a surface of revolution) that S_u × S_v alone cannot give.
#pragma once
#include <cmath>

#include "og/core/v3d.h"

namespace og::freeform {

// S_u × S_v normalised; false when it (nearly) vanishes, relative to |S_u| |S_v|, or when one
// derivative is rounding noise beside the other (a collapsed border, where S_u × S_v points
// anywhere).
inline bool RegularNormal(const V3d& su, const V3d& sv, V3d& n) {
  const V3d c = su ^ sv;
  const Real a = su.Length(), b = sv.Length(), length = c.Length();
  if (!(length > 1e-10 * a * b) || !(a > 1e-9 * b) || !(b > 1e-9 * a) || !std::isfinite(length)) return false;
  n = c / length;
  return true;
}

// Where S_u vanishes along a border v = const, inside the domain S_u ≈ δ S_uv for a step δ into
// it, so the normal tends to sign(δ) S_uv × S_v (and to sign(δ) S_u × S_uv where S_v vanishes).
// into_v (into_u) is +1 when the domain lies toward larger v (u). Zero when that fails too.
inline V3d CollapsedNormal(const V3d& su, const V3d& sv, const V3d& suv, Real into_u, Real into_v) {
  V3d n(0, 0, 0);
  const Real a = su.Length(), b = sv.Length();
  if (a <= 1e-8 * b) n = into_v * (suv ^ sv);
  else if (b <= 1e-8 * a) n = into_u * (su ^ suv);
  const Real length = n.Length();
  return length > 0 && std::isfinite(length) ? n / length : V3d(0, 0, 0);
}

}  // namespace og::freeform
