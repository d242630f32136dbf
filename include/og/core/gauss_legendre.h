// GaussLegendre5: ∫ f from a to b by five-point Gauss–Legendre on `pieces` equal sub-intervals —
// exact for polynomials up to degree 9 on each; the arc length of the curve classes.
#pragma once
#include <array>
#include <cstddef>

#include "og/core/real.h"

namespace og {

template <class F>
Real GaussLegendre5(F&& f, Real a, Real b, int pieces) {
  static constexpr std::array<Real, 5> x = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                            0.9061798459386640};
  static constexpr std::array<Real, 5> w = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                            0.2369268850561891, 0.2369268850561891};
  if (pieces < 1) pieces = 1;
  const Real h = (b - a) / pieces;
  Real sum = 0;
  for (int i = 0; i < pieces; ++i) {
    const Real mid = a + (i + 0.5) * h;
    for (std::size_t k = 0; k < 5; ++k) sum += w[k] * f(mid + 0.5 * h * x[k]);
  }
  return 0.5 * h * sum;
}

}  // namespace og
