// AdaptiveCubature: ∫∫ f( u, v ) over a rectangle by adaptive Gauss–Legendre cubature — the area,
// volume and curvature integrals of the surfaces.
#pragma once
#include <functional>

#include "og/core/real.h"

namespace og {
/// The value of an integral over a rectangle, its error estimate and the cells used.
struct CubatureResult {
  Real value = 0;
  Real error = 0;  // the estimate: Σ |7-point − 5-point| over the final cells
  int cells = 0;
  bool converged = false;
};

// Starts from `start` × `start` cells; on each cell a 7 × 7 Gauss–Legendre rule gives the value and
// its difference to the 5 × 5 rule the error; the worst cell is split into four until the error is
// at most max( relative · |value|, absolute ) or `max_cells` cells are used. Non-finite values of f
// make the result non-finite.
CubatureResult AdaptiveCubature(const std::function<Real(Real, Real)>& f, Real u1, Real u2, Real v1, Real v2,
                                Real relative = 1e-10, Real absolute = 1e-13, int start = 8, int max_cells = 20000);

}  // namespace og
