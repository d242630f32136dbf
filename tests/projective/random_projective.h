// Seeded random collineations and points for the projective tests.
#pragma once
#include <random>

#include "og/projective/collineation2d.h"

namespace og::test {

// A random collineation whose vanishing line stays clear of the box [-10, 10]² (so that every
// point used in the tests has an image), with matrix entries of order 1.
inline Collineation2d RandomCollineation(std::mt19937& rng) {
  std::uniform_real_distribution<Real> u(-1, 1);
  for (;;) {
    std::array<std::array<Real, 3>, 3> m{};
    for (auto& row : m)
      for (Real& x : row) x = u(rng);
    m[2][0] *= 0.05, m[2][1] *= 0.05, m[2][2] = 1;  // w = 1 + small · (x, y): positive on the box
    try {
      Collineation2d c;
      c.Def(m);
      const Real det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      if (std::fabs(det) > 0.05) return c;
    } catch (const Error&) {
    }
  }
}

inline P2d RandomPoint(std::mt19937& rng, Real r = 8) {
  std::uniform_real_distribution<Real> u(-r, r);
  return P2d(u(rng), u(rng));
}

}  // namespace og::test
